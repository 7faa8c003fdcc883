// Common command-line behaviour, checked on every real tool binary.
#include <gtest/gtest.h>

#include "run_tool.hpp"

namespace sslkit {
namespace {

using testing::run_tool;

class EveryTool : public ::testing::TestWithParam<const char*> {};

TEST_P(EveryTool, HelpShowsUsageAndExamples) {
  auto r = run_tool(GetParam(), {"--help"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("Usage:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Examples:"), std::string::npos) << r.out;
}

TEST_P(EveryTool, VersionNamesToolAndExitsZero) {
  auto r = run_tool(GetParam(), {"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_EQ(r.out.rfind(std::string(GetParam()) + " (sslkit) ", 0), 0u) << r.out;
  EXPECT_EQ(r.out.back(), '\n');
}

TEST_P(EveryTool, UnknownOptionIsAUsageError) {
  auto r = run_tool(GetParam(), {"--no-such-option-anywhere"});
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind(std::string(GetParam()) + ": error: ", 0), 0u) << r.err;
}

INSTANTIATE_TEST_SUITE_P(Tools, EveryTool,
                         ::testing::Values("ssl-vision-fuse", "ssl-plan-freekick", "ssl-radio",
                                           "ssl-logcut", "ssl-evaluate"),
                         [](const auto& param_info) {
                           std::string n = param_info.param;
                           for (auto& c : n)
                             if (c == '-') c = '_';
                           return n;
                         });

}  // namespace
}  // namespace sslkit
