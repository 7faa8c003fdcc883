// UDP (unicast and multicast on loopback) and serial (through a pty).
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <pty.h>
#include <unistd.h>

#include "core/error.hpp"
#include "io/serial.hpp"
#include "io/udp.hpp"

namespace sslkit {
namespace {

TEST(IoUdp, UnicastLoopback) {
  UdpReceiver rx(parse_endpoint("udp://127.0.0.1:0"));
  std::uint16_t port = rx.bound_port();
  ASSERT_NE(port, 0);
  UdpSender tx(parse_endpoint("udp://127.0.0.1:" + std::to_string(port)));
  std::string big(60000, 'b');
  ASSERT_TRUE(tx.send("hello"));
  ASSERT_TRUE(tx.send(big));
  std::string got;
  sockaddr_in from{};
  ASSERT_TRUE(rx.receive(got, 1000, &from));
  EXPECT_EQ(got, "hello");
  EXPECT_EQ(ntohs(from.sin_port), tx.local_port());
  ASSERT_TRUE(rx.receive(got, 1000));
  EXPECT_EQ(got, big);
  EXPECT_FALSE(rx.receive(got, 0)) << "nothing more: no wait";
  EXPECT_FALSE(rx.receive(got, 20)) << "timeout";
  EXPECT_THROW(tx.send(std::string(kMaxDatagram + 1, 'x')), Error);
}

TEST(IoUdp, MulticastOnLoopbackWithTwoListeners) {
  // Port chosen from the pid so parallel test runs do not collide.
  int port = 41000 + getpid() % 2000;
  std::string uri = "udp://224.5.23.99:" + std::to_string(port);
  std::unique_ptr<UdpReceiver> a, b;
  try {
    a = std::make_unique<UdpReceiver>(parse_endpoint(uri));
    b = std::make_unique<UdpReceiver>(parse_endpoint(uri));  // SO_REUSEPORT: a second tool on the same group
  } catch (const Error& e) {
    GTEST_SKIP() << "the kernel refused to join a multicast group on 127.0.0.1: " << e.message();
  }
  UdpSender tx(parse_endpoint(uri));
  std::string got;
  bool sent = tx.send("multicast!");
  if (!sent) GTEST_SKIP() << "the kernel refused to send multicast on 127.0.0.1";
  if (!a->receive(got, 1000))
    GTEST_SKIP() << "multicast on the loopback interface is not delivered here (no MULTICAST on lo?)";
  EXPECT_EQ(got, "multicast!");
  ASSERT_TRUE(b->receive(got, 1000)) << "both listeners receive the datagram";
  EXPECT_EQ(got, "multicast!");
  // TTL 0 and the loopback interface are what the sender set.
  unsigned char ttl = 99;
  socklen_t len = sizeof ttl;
  ASSERT_EQ(getsockopt(tx.fd(), IPPROTO_IP, IP_MULTICAST_TTL, &ttl, &len), 0);
  EXPECT_EQ(ttl, 0);
  in_addr ifa{};
  len = sizeof ifa;
  ASSERT_EQ(getsockopt(tx.fd(), IPPROTO_IP, IP_MULTICAST_IF, &ifa, &len), 0);
  EXPECT_STREQ(inet_ntoa(ifa), "127.0.0.1");
}

TEST(IoUdp, MulticastGroupsOnOnePortStaySeparate) {
  int port = 43000 + getpid() % 2000;
  std::unique_ptr<UdpReceiver> a;
  try {
    a = std::make_unique<UdpReceiver>(parse_endpoint("udp://224.5.23.98:" + std::to_string(port)));
  } catch (const Error& e) {
    GTEST_SKIP() << "the kernel refused to join a multicast group on 127.0.0.1: " << e.message();
  }
  UdpSender other(parse_endpoint("udp://224.5.23.97:" + std::to_string(port)));
  UdpSender mine(parse_endpoint("udp://224.5.23.98:" + std::to_string(port)));
  other.send("not for a");
  mine.send("for a");
  std::string got;
  if (!a->receive(got, 1000)) GTEST_SKIP() << "multicast on the loopback interface is not delivered here";
  EXPECT_EQ(got, "for a");
}

TEST(IoSerial, RawModeThroughPty) {
  int master = -1, slave = -1;
  char name[256];
  if (openpty(&master, &slave, name, nullptr, nullptr) != 0) GTEST_SKIP() << "no pseudo-terminals available";
  ::close(slave);
  SerialPort port(parse_endpoint(std::string("serial:") + name + "?baud=230400"));
  // Raw mode: bytes that a terminal would interpret (^C, ^D, CR, NUL, 0xff) pass unchanged.
  std::string frame("\x03\x04\r\n\x00\xff\x7f", 7);
  port.write(frame.data(), frame.size());
  std::string got;
  char buf[64];
  for (int i = 0; i < 50 && got.size() < frame.size(); ++i) {
    ssize_t n = ::read(master, buf, sizeof buf);
    if (n > 0) got.append(buf, static_cast<std::size_t>(n));
    else usleep(2000);
  }
  EXPECT_EQ(got, frame);
  ASSERT_EQ(::write(master, frame.data(), frame.size()), static_cast<ssize_t>(frame.size()));
  got.clear();
  while (got.size() < frame.size()) {
    std::size_t n = port.read(buf, sizeof buf, 500);
    if (n == 0) break;
    got.append(buf, n);
  }
  EXPECT_EQ(got, frame) << "no echo, no CR/LF translation, no signals";
  termios tio{};
  ASSERT_EQ(tcgetattr(port.fd(), &tio), 0);
  EXPECT_EQ(cfgetospeed(&tio), static_cast<speed_t>(B230400));
  EXPECT_EQ(tio.c_lflag & (ICANON | ECHO | ISIG), 0u);
  EXPECT_EQ(port.read(buf, sizeof buf, 10), 0u) << "timeout with nothing to read";
  ::close(master);
}

TEST(IoSerial, MissingDeviceIsAnError) {
  EXPECT_THROW(SerialPort(parse_endpoint("serial:/dev/does-not-exist-sslkit")), Error);
}

}  // namespace
}  // namespace sslkit
