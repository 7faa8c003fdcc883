#include "io/endpoint.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>

#include "core/error.hpp"

namespace sslkit {
namespace {

std::string addr(const in_addr& a) { return inet_ntoa(a); }

TEST(IoEndpoint, StdioAndFiles) {
  EXPECT_EQ(parse_endpoint("-").kind, EndpointKind::kStdio);
  Endpoint f = parse_endpoint("logs/match.log.gz");
  EXPECT_EQ(f.kind, EndpointKind::kFile);
  EXPECT_EQ(f.path, "logs/match.log.gz");
  EXPECT_EQ(parse_endpoint("weird:name.jsonl").kind, EndpointKind::kFile);  // only serial: is a scheme without //
}

TEST(IoEndpoint, UdpMulticastDefaultsToLoopback) {
  Endpoint e = parse_endpoint("udp://224.5.23.2:10006");
  EXPECT_EQ(e.kind, EndpointKind::kUdp);
  EXPECT_TRUE(e.multicast);
  EXPECT_EQ(e.port, 10006);
  EXPECT_EQ(addr(e.addr), "224.5.23.2");
  EXPECT_EQ(e.iface, "127.0.0.1");
  EXPECT_FALSE(e.iface_given);
  EXPECT_EQ(e.effective_ttl(), 0) << "loopback: nothing leaves the host";
  Endpoint f = parse_endpoint("udp://224.5.23.1:10003?iface=192.168.1.20");
  EXPECT_EQ(f.iface, "192.168.1.20");
  EXPECT_EQ(f.effective_ttl(), 1) << "a named interface reaches one hop: the field network";
  EXPECT_EQ(parse_endpoint("udp://224.5.23.1:10003?iface=10.0.0.1&ttl=3").effective_ttl(), 3);
  EXPECT_TRUE(parse_endpoint("udp://239.255.255.255:1").multicast);
  EXPECT_FALSE(parse_endpoint("udp://223.255.255.255:1").multicast);
  EXPECT_FALSE(parse_endpoint("udp://240.0.0.1:1").multicast);
}

TEST(IoEndpoint, UdpUnicastAndHostNames) {
  Endpoint e = parse_endpoint("udp://127.0.0.1:20011");
  EXPECT_FALSE(e.multicast);
  EXPECT_EQ(parse_endpoint("udp://localhost:5000").kind, EndpointKind::kUdp);
  EXPECT_EQ(parse_endpoint("udp://127.0.0.1:0").port, 0);
}

TEST(IoEndpoint, SerialAndSimulators) {
  Endpoint s = parse_endpoint("serial:/dev/ttyACM0?baud=921600");
  EXPECT_EQ(s.kind, EndpointKind::kSerial);
  EXPECT_EQ(s.path, "/dev/ttyACM0");
  EXPECT_EQ(s.baud, 921600);
  EXPECT_EQ(parse_endpoint("serial:/dev/ttyUSB1").baud, 115200);
  Endpoint g = parse_endpoint("grsim://127.0.0.1:20011");
  EXPECT_EQ(g.kind, EndpointKind::kGrsim);
  EXPECT_EQ(g.port, 20011);
  EXPECT_EQ(parse_endpoint("grsim://127.0.0.1").port, 20011);
  EXPECT_EQ(parse_endpoint("simctl://127.0.0.1").port, 10300);
  EXPECT_EQ(parse_endpoint("simctl://127.0.0.1:10301").port, 10301);
}

void expect_usage(const std::string& text, const std::string& fragment) {
  try {
    parse_endpoint(text, "--in");
    ADD_FAILURE() << text << " should be rejected";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << text << ": " << e.what();
    EXPECT_EQ(e.where(), "--in " + text);
  }
}

TEST(IoEndpoint, ClearUsageErrors) {
  expect_usage("", "empty");
  expect_usage("udp://224.5.23.2", "missing port");
  expect_usage("udp://:10006", "missing host");
  expect_usage("udp://224.5.23.2:70000", "0..65535");
  expect_usage("udp://224.5.23.2:abc", "not a number");
  expect_usage("udp://224.5.23.2:10006?iface=eth0", "not an IPv4 address");
  expect_usage("udp://224.5.23.2:10006?bogus=1", "unknown parameter 'bogus'");
  expect_usage("udp://224.5.23.2:10006?iface", "has no value");
  expect_usage("udp://no.such.host.invalid:1", "cannot resolve");
  expect_usage("serial:", "missing device");
  expect_usage("serial:/dev/ttyACM0?baud=fast", "not a positive number");
  expect_usage("serial:/dev/ttyACM0?baud=12345", "not a standard rate");
  expect_usage("serial:/dev/ttyACM0?speed=9600", "unknown parameter");
  expect_usage("tcp://127.0.0.1:1", "unknown scheme 'tcp://'");
  expect_usage("grsim://127.0.0.1:20011?x=1", "takes no parameters");
}

}  // namespace
}  // namespace sslkit
