// Minimal nRF24L01+ driver on SPI1: static 32-byte payloads, 2 Mbit/s, no
// auto-ack (the base station broadcasts), 2-byte hardware CRC. Receives the
// command packets and transmits the 18-byte feedback packet, then returns to
// RX. Never blocks longer than one SPI transfer.
#pragma once

#include <cstddef>
#include <cstdint>

namespace fw {

class Nrf24 {
 public:
  // Radio addresses (5 bytes): commands broadcast to all robots on one pipe,
  // feedback to the base station's pipe.
  static constexpr std::uint8_t kCommandAddr[5] = {'S', 'S', 'L', 'c', '1'};
  static constexpr std::uint8_t kFeedbackAddr[5] = {'S', 'S', 'L', 'f', '1'};

  bool init(std::uint8_t rf_channel);  // false: no chip answers on SPI1
  void set_channel(std::uint8_t rf_channel);
  std::size_t receive(std::uint8_t* buf, std::size_t cap);  // 0 = nothing
  void send(const std::uint8_t* data, std::size_t len);
  void poll();  // finishes a transmission (TX_DS) and goes back to RX
  bool present() const { return present_; }

 private:
  std::uint8_t xfer(std::uint8_t b);
  std::uint8_t command(std::uint8_t cmd, const std::uint8_t* tx, std::uint8_t* rx, std::size_t n);
  void write_reg(std::uint8_t reg, std::uint8_t v);
  std::uint8_t read_reg(std::uint8_t reg);
  void enter_rx();
  bool present_ = false;
  bool tx_busy_ = false;
  std::uint32_t tx_polls_ = 0;
};

}  // namespace fw
