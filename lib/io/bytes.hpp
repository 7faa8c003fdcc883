#pragma once
// Byte-level input and output shared by every reader and writer in sslkit.
//
//   auto in = sslkit::open_file("-");              // stdin, or a path
//   char buf[4096]; while (size_t n = in->read(buf, sizeof buf)) { ... }
//
//   auto out = sslkit::open_output_file("cut.log", {.refuse_inputs = {"match.log"}});
//   out->write(data, size); out->commit();        // temp file renamed into place
//
// Readers never see a half-written output: an AtomicFile writes to a temporary
// file in the target's directory and renames it on commit(); destroyed without
// commit (error, exception, signal), it removes the temporary file.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sslkit {

// A stream of bytes. read() may return fewer bytes than asked; 0 means end of input.
// Data errors (a corrupt gzip stream, ...) are thrown as DataError, after every
// good byte before the damage has been delivered.
class ByteSource {
 public:
  virtual ~ByteSource() = default;
  virtual std::size_t read(void* buf, std::size_t n) = 0;
  // For messages: a path, "-" (stdin) or a description.
  virtual const std::string& name() const = 0;
  // Bytes delivered by read() so far (for a gzip source: uncompressed bytes).
  virtual std::uint64_t offset() const = 0;
  // Random access, only for plain regular files.
  virtual bool seekable() const { return false; }
  virtual void seek(std::uint64_t offset);
  // A file descriptor to poll() for readability, or -1.
  virtual int poll_fd() const { return -1; }

  // Reads until n bytes or end of input; returns the count.
  std::size_t read_full(void* buf, std::size_t n);
};

// A destination for bytes. Errors throw Error; EPIPE throws BrokenPipe.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void write(const void* data, std::size_t n) = 0;
  void write(std::string_view s) { write(s.data(), s.size()); }
  virtual void flush() = 0;
  // Finishes the output successfully (flush, fsync if asked, rename into place).
  // An output destroyed without commit() is discarded where that is possible.
  virtual void commit() = 0;
  virtual const std::string& name() const = 0;
  virtual std::uint64_t offset() const = 0;  // bytes written so far
};

// ---- sources ----------------------------------------------------------------

// Reads a file descriptor (optionally owning it). Retries EINTR.
class FdSource : public ByteSource {
 public:
  FdSource(int fd, std::string name, bool owns);
  ~FdSource() override;
  FdSource(const FdSource&) = delete;
  FdSource& operator=(const FdSource&) = delete;
  std::size_t read(void* buf, std::size_t n) override;
  const std::string& name() const override { return name_; }
  std::uint64_t offset() const override { return offset_; }
  bool seekable() const override { return seekable_; }
  void seek(std::uint64_t offset) override;
  int poll_fd() const override { return fd_; }
  int fd() const { return fd_; }

 private:
  int fd_;
  std::string name_;
  bool owns_;
  bool seekable_ = false;
  std::uint64_t offset_ = 0;
};

// Bytes held in memory (tests, fuzzing, datagrams).
class MemorySource : public ByteSource {
 public:
  explicit MemorySource(std::string data, std::string name = "<memory>")
      : data_(std::move(data)), name_(std::move(name)) {}
  std::size_t read(void* buf, std::size_t n) override;
  const std::string& name() const override { return name_; }
  std::uint64_t offset() const override { return pos_; }
  bool seekable() const override { return true; }
  void seek(std::uint64_t offset) override;

 private:
  std::string data_;
  std::string name_;
  std::size_t pos_ = 0;
};

// Lets a reader look at the first bytes (format detection) and then read them
// again. Holds at most what was peeked.
class PeekSource : public ByteSource {
 public:
  explicit PeekSource(std::unique_ptr<ByteSource> inner) : inner_(std::move(inner)) {}
  // Up to n bytes from the current position, fewer only at end of input.
  std::string_view peek(std::size_t n);
  std::size_t read(void* buf, std::size_t n) override;
  const std::string& name() const override { return inner_->name(); }
  std::uint64_t offset() const override { return offset_; }
  bool seekable() const override { return inner_->seekable(); }
  void seek(std::uint64_t offset) override;
  int poll_fd() const override { return inner_->poll_fd(); }

 private:
  std::unique_ptr<ByteSource> inner_;
  std::string ahead_;  // peeked, not yet read
  std::uint64_t offset_ = 0;
};

// "-" is stdin (not owned); anything else is opened read-only.
// Throws Error("cannot open ...: REASON", path).
std::unique_ptr<FdSource> open_file(const std::string& path);

// ---- sinks ------------------------------------------------------------------

// Buffered writes to a file descriptor. EPIPE throws BrokenPipe.
class FdSink : public ByteSink {
 public:
  FdSink(int fd, std::string name, bool owns);
  ~FdSink() override;
  FdSink(const FdSink&) = delete;
  FdSink& operator=(const FdSink&) = delete;
  void write(const void* data, std::size_t n) override;
  using ByteSink::write;
  void flush() override;
  void commit() override;
  const std::string& name() const override { return name_; }
  std::uint64_t offset() const override { return offset_; }
  int fd() const { return fd_; }

 protected:
  void write_through(const char* p, std::size_t n);
  int fd_;
  std::string name_;
  bool owns_;
  std::vector<char> buf_;
  std::size_t used_ = 0;
  std::uint64_t offset_ = 0;
};

// Collects the bytes in memory (tests).
class StringSink : public ByteSink {
 public:
  explicit StringSink(std::string name = "<memory>") : name_(std::move(name)) {}
  void write(const void* data, std::size_t n) override;
  using ByteSink::write;
  void flush() override {}
  void commit() override { committed_ = true; }
  const std::string& name() const override { return name_; }
  std::uint64_t offset() const override { return data_.size(); }
  const std::string& data() const { return data_; }
  bool committed() const { return committed_; }

 private:
  std::string name_;
  std::string data_;
  bool committed_ = false;
};

struct OutputOptions {
  bool fsync = false;                       // fsync the file (and directory) on commit
  std::vector<std::string> refuse_inputs;   // paths this output must not overwrite
};

// A file written under a temporary name next to the target, renamed on commit().
// Targets that are not regular files (/dev/null, a FIFO, a terminal) are written
// in place: renaming over them would replace the device node.
class AtomicFile : public FdSink {
 public:
  AtomicFile(const std::string& path, const OutputOptions& opts = {});
  ~AtomicFile() override;
  void commit() override;
  bool committed() const { return committed_; }
  const std::string& temp_path() const { return temp_; }

 private:
  std::string path_;
  std::string temp_;  // empty when writing in place
  bool fsync_;
  bool committed_ = false;
};

// "-" is stdout; anything else an AtomicFile. Throws UsageError when the output
// is the same file as one of opts.refuse_inputs.
std::unique_ptr<ByteSink> open_output_file(const std::string& path, const OutputOptions& opts = {});

// True when both paths name the same existing file (same device and inode).
// "-" and missing files are never the same as anything.
bool same_file(const std::string& a, const std::string& b);

// True when the name ends with suffix (ASCII, case-sensitive).
bool ends_with(std::string_view name, std::string_view suffix);

}  // namespace sslkit
