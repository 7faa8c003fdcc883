#pragma once
// Decode hand-built bytes with the generated classes and re-encode them: the
// bytes must come back identical (field order, packing, varint and zigzag forms).
#include <gtest/gtest.h>

#include <string>

#include "io/fixture.hpp"

namespace sslkit::test {

template <class M>
M decode_exact(const std::string& hex_text) {
  const std::string bytes = unhex(hex_text);
  M m;
  EXPECT_TRUE(m.ParseFromString(bytes)) << "does not parse (or lacks required fields): " << M::descriptor()->name();
  EXPECT_TRUE(m.unknown_fields().empty()) << "every field must be known: " << M::descriptor()->name();
  EXPECT_EQ(hex(m.SerializeAsString()), hex(bytes)) << "re-encoding differs for " << M::descriptor()->name();
  return m;
}

}  // namespace sslkit::test
