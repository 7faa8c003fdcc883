#include "io/gzip.hpp"

#include <zlib.h>

#include <cstring>
#include <vector>

#include "core/error.hpp"

namespace sslkit {
namespace {
constexpr std::size_t kChunk = 64 * 1024;
constexpr int kGzipWindow = 16 + MAX_WBITS;  // 16+: gzip wrapper, not zlib/raw
}  // namespace

struct GzipSource::State {
  z_stream zs{};
  std::vector<unsigned char> in = std::vector<unsigned char>(kChunk);
  std::string pending_error;  // thrown on the read after the last good bytes
};

GzipSource::GzipSource(std::unique_ptr<ByteSource> compressed)
    : inner_(std::move(compressed)), z_(std::make_unique<State>()) {
  if (inflateInit2(&z_->zs, kGzipWindow) != Z_OK) throw Error("zlib inflateInit2 failed", inner_->name());
}

GzipSource::~GzipSource() { inflateEnd(&z_->zs); }

std::size_t GzipSource::read(void* buf, std::size_t n) {
  if (!z_->pending_error.empty()) {
    finished_ = true;
    std::string e = std::move(z_->pending_error);
    z_->pending_error.clear();
    throw DataError(e, inner_->name() + ": compressed offset " + std::to_string(in_total_) +
                           ", uncompressed offset " + std::to_string(out_total_));
  }
  if (finished_ || n == 0) return 0;
  z_stream& zs = z_->zs;
  auto* out = static_cast<unsigned char*>(buf);
  std::size_t produced = 0;
  auto fail = [&](std::string what) -> std::size_t {
    // Deliver what inflated cleanly first; the error follows on the next read.
    z_->pending_error = std::move(what);
    if (produced > 0) return produced;
    return read(buf, n);
  };
  while (produced == 0) {
    if (zs.avail_in == 0) {
      std::size_t r = inner_->read(z_->in.data(), z_->in.size());
      zs.next_in = z_->in.data();
      zs.avail_in = static_cast<uInt>(r);
      if (r == 0) {
        if (member_done_) {  // clean end after a complete member
          finished_ = true;
          return 0;
        }
        return fail("truncated gzip stream: the compressed data ends inside a member");
      }
    }
    if (member_done_) {
      // More input after a finished member: it must be another member (concatenation).
      if (zs.next_in[0] != 0x1f) return fail("data after the end of the gzip stream is not a gzip member");
      inflateReset(&zs);
      member_done_ = false;
    }
    zs.next_out = out + produced;
    zs.avail_out = static_cast<uInt>(std::min<std::size_t>(n - produced, 1u << 30));
    uInt in_before = zs.avail_in;
    uInt out_before = zs.avail_out;
    int ret = inflate(&zs, Z_NO_FLUSH);
    in_total_ += in_before - zs.avail_in;
    std::size_t got = out_before - zs.avail_out;
    produced += got;
    out_total_ += got;
    if (ret == Z_STREAM_END) {
      member_done_ = true;
    } else if (ret == Z_NEED_DICT || ret == Z_DATA_ERROR || ret == Z_MEM_ERROR || ret == Z_STREAM_ERROR) {
      return fail(std::string("corrupt gzip data: ") + (zs.msg ? zs.msg : "inflate failed"));
    }
    // Z_OK / Z_BUF_ERROR: loop to refill input or return what we have.
  }
  return produced;
}

struct GzipSink::State {
  z_stream zs{};
  std::vector<unsigned char> out = std::vector<unsigned char>(kChunk);
};

GzipSink::GzipSink(std::unique_ptr<ByteSink> inner, int level)
    : inner_(std::move(inner)), z_(std::make_unique<State>()) {
  if (level < 1 || level > 9) throw UsageError("gzip level must be 1..9, got " + std::to_string(level));
  if (deflateInit2(&z_->zs, level, Z_DEFLATED, kGzipWindow, 8, Z_DEFAULT_STRATEGY) != Z_OK)
    throw Error("zlib deflateInit2 failed", inner_->name());
}

GzipSink::~GzipSink() { deflateEnd(&z_->zs); }

void GzipSink::pump(int flush_mode) {
  z_stream& zs = z_->zs;
  for (;;) {
    zs.next_out = z_->out.data();
    zs.avail_out = static_cast<uInt>(z_->out.size());
    int ret = deflate(&zs, flush_mode);
    if (ret == Z_STREAM_ERROR) throw Error("zlib deflate failed", inner_->name());
    std::size_t have = z_->out.size() - zs.avail_out;
    if (have > 0) inner_->write(z_->out.data(), have);
    if (flush_mode == Z_FINISH) {
      if (ret == Z_STREAM_END) return;
    } else if (zs.avail_out != 0 && zs.avail_in == 0) {
      return;  // all input consumed and the output not full: done for now
    }
  }
}

void GzipSink::write(const void* data, std::size_t n) {
  if (committed_) throw Error("write after commit", inner_->name());
  const auto* p = static_cast<const unsigned char*>(data);
  in_total_ += n;
  while (n > 0) {
    std::size_t k = std::min<std::size_t>(n, 1u << 30);
    z_->zs.next_in = const_cast<unsigned char*>(p);  // zlib's API is not const-correct
    z_->zs.avail_in = static_cast<uInt>(k);
    pump(Z_NO_FLUSH);
    p += k;
    n -= k;
  }
}

void GzipSink::flush() {
  if (committed_) return;
  z_->zs.avail_in = 0;
  pump(Z_SYNC_FLUSH);
  inner_->flush();
}

void GzipSink::commit() {
  if (committed_) return;
  z_->zs.avail_in = 0;
  pump(Z_FINISH);
  committed_ = true;
  inner_->commit();
}

bool is_gzip_magic(std::string_view head) {
  return head.size() >= 2 && static_cast<unsigned char>(head[0]) == 0x1f &&
         static_cast<unsigned char>(head[1]) == 0x8b;
}

std::unique_ptr<PeekSource> auto_decompress(std::unique_ptr<ByteSource> src) {
  auto peek = std::make_unique<PeekSource>(std::move(src));
  if (!is_gzip_magic(peek->peek(2))) return peek;
  return std::make_unique<PeekSource>(std::make_unique<GzipSource>(std::move(peek)));
}

std::unique_ptr<PeekSource> open_input(const std::string& path) { return auto_decompress(open_file(path)); }

std::unique_ptr<ByteSink> open_output(const std::string& path, const GzipOutputOptions& opts) {
  auto file = open_output_file(path, opts.file);
  if (opts.gzip_by_name && ends_with(path, ".gz")) return std::make_unique<GzipSink>(std::move(file), opts.level);
  return file;
}

}  // namespace sslkit
