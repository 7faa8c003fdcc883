#include "core/diag.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace sslkit {

TEST(Diag, ToolNameFromArgv0) {
  set_tool_name("/usr/local/bin/ssl-logcut");
  EXPECT_EQ(tool_name(), "ssl-logcut");
  set_tool_name("ssl-radio");
  EXPECT_EQ(tool_name(), "ssl-radio");
}

TEST(Diag, ErrorMessageNamesWhere) {
  DataError e("record size 4294967295 exceeds the 16 MiB cap", "match.log offset 1234");
  EXPECT_EQ(e.message(), "record size 4294967295 exceeds the 16 MiB cap (match.log offset 1234)");
  Error plain("boom");
  EXPECT_EQ(plain.message(), "boom");
}

TEST(Diag, WarningsAreCounted) {
  testing::internal::CaptureStderr();
  set_tool_name("t");
  auto before = warning_count();
  warn("skipped 3 bytes", "x.log offset 16");
  std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(warning_count(), before + 1);
  EXPECT_EQ(err, "t: warning: skipped 3 bytes (x.log offset 16)\n");
}

}  // namespace sslkit
