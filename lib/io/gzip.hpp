#pragma once
// Streaming gzip through zlib, as ByteSource / ByteSink decorators.
//
//   auto in = sslkit::open_input("match.log.gz");   // gzip or not, decided by the magic bytes
//   auto out = sslkit::open_output("cut.log.gz");    // gzip because of the name; atomic
//
// Official logs are distributed as .log.gz and often end in a truncated gzip tail;
// GzipSource delivers every byte before the damage, then throws DataError naming
// both the compressed and the uncompressed offset.
#include <memory>
#include <string>

#include "io/bytes.hpp"

namespace sslkit {

// Inflates a gzip stream (concatenated members allowed, as `cat a.gz b.gz` makes).
class GzipSource : public ByteSource {
 public:
  explicit GzipSource(std::unique_ptr<ByteSource> compressed);
  ~GzipSource() override;
  GzipSource(const GzipSource&) = delete;
  GzipSource& operator=(const GzipSource&) = delete;
  std::size_t read(void* buf, std::size_t n) override;
  const std::string& name() const override { return inner_->name(); }
  std::uint64_t offset() const override { return out_total_; }
  int poll_fd() const override { return inner_->poll_fd(); }
  std::uint64_t compressed_offset() const { return in_total_; }

 private:
  struct State;
  std::unique_ptr<ByteSource> inner_;
  std::unique_ptr<State> z_;
  std::uint64_t in_total_ = 0;   // compressed bytes consumed by inflate
  std::uint64_t out_total_ = 0;  // uncompressed bytes delivered
  bool member_done_ = false;     // between members (or at the clean end)
  bool finished_ = false;
};

// Deflates into another sink as one gzip member. commit() finishes the member and
// commits the inner sink; without commit() the inner sink is discarded with it.
class GzipSink : public ByteSink {
 public:
  // level: zlib compression level 1 (fast) .. 9 (small); 6 is zlib's default.
  explicit GzipSink(std::unique_ptr<ByteSink> inner, int level = 6);
  ~GzipSink() override;
  GzipSink(const GzipSink&) = delete;
  GzipSink& operator=(const GzipSink&) = delete;
  void write(const void* data, std::size_t n) override;
  using ByteSink::write;
  void flush() override;  // Z_SYNC_FLUSH, so a reader downstream of a pipe sees the data
  void commit() override;
  const std::string& name() const override { return inner_->name(); }
  std::uint64_t offset() const override { return in_total_; }

 private:
  void pump(int flush_mode);
  struct State;
  std::unique_ptr<ByteSink> inner_;
  std::unique_ptr<State> z_;
  std::uint64_t in_total_ = 0;
  bool committed_ = false;
};

// True when the bytes start with the gzip magic 1f 8b.
bool is_gzip_magic(std::string_view head);

// Wraps src in a GzipSource when its first bytes are the gzip magic (the file name
// does not matter). The result can peek again at the (uncompressed) first bytes.
std::unique_ptr<PeekSource> auto_decompress(std::unique_ptr<ByteSource> src);

// open_file + auto_decompress. "-" is stdin.
std::unique_ptr<PeekSource> open_input(const std::string& path);

struct GzipOutputOptions {
  OutputOptions file;
  int level = 6;          // used when the output is compressed
  bool gzip_by_name = true;  // compress when the name ends in .gz
};

// open_output_file, gzip'd when the name ends in ".gz".
std::unique_ptr<ByteSink> open_output(const std::string& path, const GzipOutputOptions& opts = {});

}  // namespace sslkit
