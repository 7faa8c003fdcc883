#include "io/bytes.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/error.hpp"

namespace sslkit {
namespace {

std::string errno_text(int err) { return std::strerror(err); }

std::string dir_of(const std::string& path) {
  auto slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  auto slash = path.rfind('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

constexpr std::size_t kSinkBuffer = 64 * 1024;

}  // namespace

// ---- ByteSource --------------------------------------------------------------

void ByteSource::seek(std::uint64_t) {
  throw Error("random access is not possible on this input", name());
}

std::size_t ByteSource::read_full(void* buf, std::size_t n) {
  auto* p = static_cast<char*>(buf);
  std::size_t got = 0;
  while (got < n) {
    std::size_t r = read(p + got, n - got);
    if (r == 0) break;
    got += r;
  }
  return got;
}

FdSource::FdSource(int fd, std::string name, bool owns) : fd_(fd), name_(std::move(name)), owns_(owns) {
  struct stat st {};
  // Only regular files can seek reliably; pipes and terminals report ESPIPE or lie.
  seekable_ = ::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode);
}

FdSource::~FdSource() {
  if (owns_ && fd_ >= 0) ::close(fd_);
}

std::size_t FdSource::read(void* buf, std::size_t n) {
  for (;;) {
    ssize_t r = ::read(fd_, buf, n);
    if (r >= 0) {
      offset_ += static_cast<std::uint64_t>(r);
      return static_cast<std::size_t>(r);
    }
    if (errno == EINTR) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;  // non-blocking fd: nothing now
    throw Error("read failed: " + errno_text(errno), name_);
  }
}

void FdSource::seek(std::uint64_t offset) {
  if (!seekable_) ByteSource::seek(offset);
  if (::lseek(fd_, static_cast<off_t>(offset), SEEK_SET) < 0)
    throw Error("seek failed: " + errno_text(errno), name_);
  offset_ = offset;
}

std::size_t MemorySource::read(void* buf, std::size_t n) {
  std::size_t k = std::min(n, data_.size() - pos_);
  std::memcpy(buf, data_.data() + pos_, k);
  pos_ += k;
  return k;
}

void MemorySource::seek(std::uint64_t offset) {
  if (offset > data_.size()) throw Error("seek beyond the end", name_);
  pos_ = static_cast<std::size_t>(offset);
}

std::string_view PeekSource::peek(std::size_t n) {
  while (ahead_.size() < n) {
    char tmp[4096];
    std::size_t want = std::min(sizeof tmp, n - ahead_.size());
    std::size_t r = inner_->read(tmp, want);
    if (r == 0) break;
    ahead_.append(tmp, r);
  }
  return std::string_view(ahead_).substr(0, std::min(n, ahead_.size()));
}

std::size_t PeekSource::read(void* buf, std::size_t n) {
  if (!ahead_.empty()) {
    std::size_t k = std::min(n, ahead_.size());
    std::memcpy(buf, ahead_.data(), k);
    ahead_.erase(0, k);
    offset_ += k;
    return k;
  }
  std::size_t r = inner_->read(buf, n);
  offset_ += r;
  return r;
}

void PeekSource::seek(std::uint64_t offset) {
  inner_->seek(offset);
  ahead_.clear();
  offset_ = offset;
}

std::unique_ptr<FdSource> open_file(const std::string& path) {
  if (path == "-") return std::make_unique<FdSource>(0, "-", false);
  int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw Error("cannot open for reading: " + errno_text(errno), path);
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    ::close(fd);
    throw Error("is a directory, not a file", path);
  }
  return std::make_unique<FdSource>(fd, path, true);
}

// ---- sinks ---------------------------------------------------------------------

FdSink::FdSink(int fd, std::string name, bool owns)
    : fd_(fd), name_(std::move(name)), owns_(owns), buf_(kSinkBuffer) {}

FdSink::~FdSink() {
  // Best effort: a sink destroyed without flush/commit still delivers what it has
  // (stdout in a tool that ends by exception); errors here cannot be reported.
  try {
    if (fd_ >= 0 && used_ > 0) flush();
  } catch (...) {
  }
  if (owns_ && fd_ >= 0) ::close(fd_);
}

void FdSink::write_through(const char* p, std::size_t n) {
  while (n > 0) {
    ssize_t w = ::write(fd_, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      if (errno == EPIPE) throw BrokenPipe();
      throw Error("write failed: " + errno_text(errno), name_);
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
}

void FdSink::write(const void* data, std::size_t n) {
  const auto* p = static_cast<const char*>(data);
  offset_ += n;
  if (used_ + n <= buf_.size()) {
    std::memcpy(buf_.data() + used_, p, n);
    used_ += n;
    return;
  }
  flush();
  if (n >= buf_.size()) {
    write_through(p, n);
  } else {
    std::memcpy(buf_.data(), p, n);
    used_ = n;
  }
}

void FdSink::flush() {
  if (used_ == 0) return;
  std::size_t n = used_;
  used_ = 0;  // a failed write is not retried by the destructor
  write_through(buf_.data(), n);
}

void FdSink::commit() { flush(); }

void StringSink::write(const void* data, std::size_t n) {
  data_.append(static_cast<const char*>(data), n);
}

AtomicFile::AtomicFile(const std::string& path, const OutputOptions& opts)
    : FdSink(-1, path, true), path_(path), fsync_(opts.fsync) {
  for (const auto& in : opts.refuse_inputs)
    if (same_file(path, in)) throw UsageError("output file is also an input; refusing to overwrite it", path);
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) throw UsageError("output is a directory", path);
    fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw Error("cannot open for writing: " + errno_text(errno), path);
    return;
  }
  std::string tmpl = dir_of(path) + "/." + base_of(path) + ".tmp.XXXXXX";
  std::vector<char> name(tmpl.begin(), tmpl.end());
  name.push_back('\0');
  fd_ = ::mkostemp(name.data(), O_CLOEXEC);
  if (fd_ < 0) throw Error("cannot create a temporary file next to the output: " + errno_text(errno), path);
  temp_ = name.data();
  // mkstemp creates 0600; give the result the permissions a plain open() would.
  mode_t mask = ::umask(0);
  ::umask(mask);
  mode_t mode = 0666 & ~mask;
  if (::stat(path.c_str(), &st) == 0) mode = st.st_mode & 07777;  // keep an existing file's mode
  ::fchmod(fd_, mode);
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !temp_.empty()) {
    used_ = 0;  // discard: nothing of an uncommitted output reaches the target
    ::unlink(temp_.c_str());
  }
}

void AtomicFile::commit() {
  if (committed_) return;
  flush();
  if (fsync_ && ::fsync(fd_) != 0) throw Error("fsync failed: " + errno_text(errno), path_);
  if (!temp_.empty()) {
    if (::close(fd_) != 0) {
      fd_ = -1;
      throw Error("close failed: " + errno_text(errno), path_);
    }
    fd_ = -1;
    if (::rename(temp_.c_str(), path_.c_str()) != 0)
      throw Error("cannot rename the temporary file into place: " + errno_text(errno), path_);
    if (fsync_) {
      int dfd = ::open(dir_of(path_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
      if (dfd >= 0) {
        ::fsync(dfd);
        ::close(dfd);
      }
    }
  }
  committed_ = true;
}

std::unique_ptr<ByteSink> open_output_file(const std::string& path, const OutputOptions& opts) {
  if (path == "-") return std::make_unique<FdSink>(1, "-", false);
  return std::make_unique<AtomicFile>(path, opts);
}

bool same_file(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return false;
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) != 0 || ::stat(b.c_str(), &sb) != 0) return false;
  return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

bool ends_with(std::string_view name, std::string_view suffix) {
  return name.size() >= suffix.size() && name.substr(name.size() - suffix.size()) == suffix;
}

}  // namespace sslkit
