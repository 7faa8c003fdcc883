#include "io/bytes.hpp"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>

#include "core/error.hpp"
#include "io/fixture.hpp"

namespace sslkit {
namespace {
using test::TempDir;

int count_entries(const std::string& dir) {
  int n = 0;
  for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(dir)) ++n;
  return n;
}

TEST(IoBytes, AtomicFileAppearsOnlyOnCommit) {
  TempDir dir;
  std::string path = dir / "out.bin";
  {
    AtomicFile f(path);
    f.write("hello");
    f.flush();
    EXPECT_FALSE(std::filesystem::exists(path)) << "the target must not exist before commit";
    EXPECT_TRUE(std::filesystem::exists(f.temp_path()));
    EXPECT_EQ(f.temp_path().rfind(dir.path(), 0), 0u) << "temp file must be in the target directory";
    f.commit();
  }
  EXPECT_EQ(test::read_file(path), "hello");
  EXPECT_EQ(count_entries(dir.path()), 1) << "no temporary file left behind";
}

TEST(IoBytes, AtomicFileWithoutCommitLeavesOldContentAndNoTemp) {
  TempDir dir;
  std::string path = dir / "out.bin";
  test::write_file(path, "old");
  {
    AtomicFile f(path);
    f.write(std::string(200000, 'x'));  // more than the buffer: bytes reached the temp file
  }
  EXPECT_EQ(test::read_file(path), "old");
  EXPECT_EQ(count_entries(dir.path()), 1);
}

TEST(IoBytes, AtomicFileKeepsModeOfExistingFile) {
  TempDir dir;
  std::string path = dir / "out.bin";
  test::write_file(path, "old");
  ::chmod(path.c_str(), 0640);
  AtomicFile f(path);
  f.write("new");
  f.commit();
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(IoBytes, RefusesToOverwriteAnInput) {
  TempDir dir;
  std::string in = dir / "in.log";
  test::write_file(in, "data");
  std::string alias = dir / "alias.log";
  ASSERT_EQ(::link(in.c_str(), alias.c_str()), 0);
  OutputOptions o;
  o.refuse_inputs = {in};
  EXPECT_THROW(open_output_file(alias, o), UsageError);  // same inode through another name
  EXPECT_TRUE(same_file(in, alias));
  EXPECT_FALSE(same_file(in, dir / "missing"));
  EXPECT_FALSE(same_file("-", "-"));
  EXPECT_EQ(test::read_file(in), "data");
}

TEST(IoBytes, NonRegularTargetIsWrittenInPlace) {
  // Renaming over /dev/null would replace the device node.
  auto out = open_output_file("/dev/null");
  out->write("discarded");
  out->commit();
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST(IoBytes, BrokenPipeIsReported) {
  std::signal(SIGPIPE, SIG_IGN);  // as the tools do (core/signals)
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ::close(fds[0]);
  FdSink sink(fds[1], "pipe", true);
  sink.write("x");
  EXPECT_THROW(sink.flush(), BrokenPipe);
}

TEST(IoBytes, FileSourceReadsAndSeeks) {
  TempDir dir;
  std::string path = dir / "f";
  test::write_file(path, "0123456789");
  auto src = open_file(path);
  char buf[4];
  EXPECT_EQ(src->read_full(buf, 4), 4u);
  EXPECT_EQ(std::string(buf, 4), "0123");
  EXPECT_TRUE(src->seekable());
  src->seek(7);
  EXPECT_EQ(src->read_full(buf, 4), 3u);
  EXPECT_EQ(std::string(buf, 3), "789");
  EXPECT_EQ(src->offset(), 10u);
  EXPECT_THROW(open_file(dir / "missing"), Error);
  EXPECT_THROW(open_file(dir.path()), Error);
}

TEST(IoBytes, PeekThenReadGivesAllBytes) {
  PeekSource p(std::make_unique<MemorySource>("abcdef"));
  EXPECT_EQ(p.peek(3), "abc");
  EXPECT_EQ(p.peek(10), "abcdef");
  char buf[8];
  EXPECT_EQ(p.read_full(buf, 8), 6u);
  EXPECT_EQ(std::string(buf, 6), "abcdef");
  EXPECT_EQ(p.offset(), 6u);
}

}  // namespace
}  // namespace sslkit
