#pragma once
// A serial port (radio transceiver) in raw mode, as serial:DEVICE?baud=N names it.
//
//   sslkit::SerialPort port(sslkit::parse_endpoint("serial:/dev/ttyACM0?baud=921600"));
//   port.write(frame.data(), frame.size());
//   char buf[256]; std::size_t n = port.read(buf, sizeof buf, /*timeout_ms=*/10);
#include <cstddef>
#include <string>

#include "io/endpoint.hpp"

namespace sslkit {

class SerialPort {
 public:
  // Opens the device non-blocking, no controlling terminal, and sets raw 8N1 at
  // ep.baud (no echo, no line discipline, no flow control). Error naming the device.
  explicit SerialPort(const Endpoint& ep);
  // For tests and already-open descriptors (e.g. a pty); configures it the same way.
  SerialPort(int fd, std::string name, int baud);
  ~SerialPort();
  SerialPort(const SerialPort&) = delete;
  SerialPort& operator=(const SerialPort&) = delete;

  // Up to n bytes, waiting at most timeout_ms (-1 forever) for the first; 0 on timeout.
  std::size_t read(void* buf, std::size_t n, int timeout_ms);
  // All n bytes, waiting for the device to drain as needed; Error after timeout_ms.
  void write(const void* data, std::size_t n, int timeout_ms = 1000);
  int fd() const { return fd_; }
  const std::string& name() const { return name_; }

 private:
  void configure(int baud);
  int fd_ = -1;
  std::string name_;
};

}  // namespace sslkit
