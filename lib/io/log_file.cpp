#include "io/log_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <limits>

#include "core/diag.hpp"
#include "core/error.hpp"

namespace sslkit {

namespace {

constexpr std::size_t kInitialBuffer = 256 * 1024;
constexpr std::size_t kMaxKeptDamage = 1000;
constexpr std::string_view kIndexMagic = "INDEXED";
constexpr std::size_t kIndexTail = 8 + 7;  // back-offset + "INDEXED"

struct Header {
  std::int64_t t;
  std::int32_t type;
  std::int64_t size;  // signed and widened: negative sizes must stay visible
};

Header parse_header(const char* p) {
  Header h;
  h.t = static_cast<std::int64_t>(get_be64(p));
  h.type = static_cast<std::int32_t>(get_be32(p + 8));
  h.size = static_cast<std::int32_t>(get_be32(p + 12));
  // Qt's QDataStream writes a null QByteArray as size 0xFFFFFFFF with no bytes
  // (PROTOCOLS.md §4): that is an empty payload, not damage.
  if (h.size == -1) h.size = 0;
  return h;
}

std::uint64_t abs_diff(std::int64_t a, std::int64_t b) {
  // Difference of two int64 always fits in uint64 (modular arithmetic).
  return a > b ? static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b)
               : static_cast<std::uint64_t>(b) - static_cast<std::uint64_t>(a);
}

}  // namespace

std::string LogDamage::where() const {
  if (end > begin) return file + ": bytes " + std::to_string(begin) + ".." + std::to_string(end);
  return file + ": offset " + std::to_string(begin);
}

// ---- LogReader ---------------------------------------------------------------

LogReader::LogReader(const std::string& path, LogReaderOptions opts)
    : src_(open_input(path)), opts_(std::move(opts)) {
  init();
}

LogReader::LogReader(std::unique_ptr<ByteSource> src, LogReaderOptions opts)
    : src_(auto_decompress(std::move(src))), opts_(std::move(opts)) {
  init();
}

LogReader::~LogReader() = default;

const std::string& LogReader::name() const { return src_->name(); }

void LogReader::init() {
  if (opts_.max_record > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    opts_.max_record = static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max());
  buf_.resize(kInitialBuffer);
  std::size_t avail = fill(kLogHeaderSize);
  if (avail < kLogMagic.size() || std::memcmp(buf_.data() + pos_, kLogMagic.data(), kLogMagic.size()) != 0)
    throw DataError(avail == 0 ? "empty input, not an SSL log file" : "not an SSL log file (no SSL_LOG_FILE header)",
                    name() + ": offset 0");
  if (avail < kLogHeaderSize) throw DataError("truncated SSL log file header", name() + ": offset 12");
  version_ = static_cast<std::int32_t>(get_be32(buf_.data() + pos_ + 12));
  if (version_ != kLogVersion)
    throw DataError("unsupported SSL log format version " + std::to_string(version_) + " (only version 1 is read)",
                    name() + ": offset 12");
  pos_ += kLogHeaderSize;
}

std::size_t LogReader::fill(std::size_t want) {
  if (end_ - pos_ >= want || eof_) return end_ - pos_;
  if (pos_ + want > buf_.size()) {
    // Slide the unread bytes to the front.
    std::memmove(buf_.data(), buf_.data() + pos_, end_ - pos_);
    base_ += pos_;
    end_ -= pos_;
    pos_ = 0;
  }
  while (end_ - pos_ < want) {
    // Grow (doubling, at most to `want`, which callers bound by the size cap) only
    // as data actually arrives: a header claiming 16 MiB in a short input costs nothing.
    if (end_ == buf_.size()) buf_.resize(std::min(std::max(buf_.size() * 2, kInitialBuffer), pos_ + want));
    std::size_t r = 0;
    try {
      r = src_->read(buf_.data() + end_, buf_.size() - end_);
    } catch (const DataError& e) {
      source_error_ = e.message();
      eof_ = true;
      break;
    }
    if (r == 0) {
      eof_ = true;
      break;
    }
    end_ += r;
  }
  return end_ - pos_;
}

bool LogReader::plausible(std::int64_t t, std::int32_t type, std::int64_t size) const {
  if (size < 0 || static_cast<std::uint64_t>(size) > opts_.max_record) return false;
  if (type < 0 || type > opts_.max_type) return false;
  if (type == static_cast<std::int32_t>(LogType::kIndex2021) && t == 0) return true;  // the index has t = 0
  if (!have_last_t_) return t >= 0;
  return abs_diff(t, last_t_) <= static_cast<std::uint64_t>(opts_.resync_window_ns);
}

void LogReader::report(std::uint64_t begin, std::uint64_t end, std::string what) {
  if (!source_error_.empty() && eof_) {
    what += "; " + source_error_;
    source_error_.clear();  // reported once
  }
  ++damage_count_;
  LogDamage d{name(), begin, end, std::move(what)};
  if (opts_.on_damage)
    opts_.on_damage(d);
  else
    warn(d.what, d.where());
  if (damage_.size() < kMaxKeptDamage) damage_.push_back(std::move(d));
}

bool LogReader::resync_from(std::uint64_t damage_begin, const std::string& why) {
  if (!opts_.resync) {
    report(damage_begin, damage_begin, why + "; stopping here");
    stopped_ = true;
    return false;
  }
  // Scan forward one byte at a time for a record header that is plausible and
  // either strongly so or followed by another plausible header (or the end of the
  // data): random bytes essentially never pass, a real record almost always does.
  pos_ += 1;
  for (;;) {
    std::size_t avail = fill(kRecordHeaderSize);
    if (avail < kRecordHeaderSize) {
      std::uint64_t end = offset() + avail;
      pos_ = end_;
      report(damage_begin, end, why + "; no valid record after it up to the end of the data");
      stopped_ = true;
      return false;
    }
    Header h = parse_header(buf_.data() + pos_);
    if (plausible(h.t, h.type, h.size)) {
      std::size_t rec = kRecordHeaderSize + static_cast<std::size_t>(h.size);
      avail = fill(rec + kRecordHeaderSize);
      // A known type with a timestamp near the last good one is already strong
      // evidence (~1e-16 for random bytes); otherwise the next header must agree.
      bool accept = have_last_t_ && h.type <= static_cast<std::int32_t>(LogType::kIndex2021) && avail >= rec;
      if (!accept && avail >= rec + kRecordHeaderSize) {
        Header n = parse_header(buf_.data() + pos_ + rec);
        bool saved_have = have_last_t_;
        std::int64_t saved_t = last_t_;
        have_last_t_ = true;
        last_t_ = (h.type == static_cast<std::int32_t>(LogType::kIndex2021) && h.t == 0) ? saved_t : h.t;
        accept = plausible(n.t, n.type, n.size);
        have_last_t_ = saved_have;
        last_t_ = saved_t;
      } else if (!accept && avail >= rec) {
        accept = true;  // the data ends within the next header: nothing to confirm against
      }
      if (accept) {
        std::uint64_t at = offset();
        report(damage_begin, at, why + "; skipped " + std::to_string(at - damage_begin) +
                                     " bytes to the next valid record");
        return true;
      }
    }
    pos_ += 1;
  }
}

bool LogReader::next(LogRecord& rec) {
  LogRecordView v;
  if (!next_view(v)) return false;
  rec.t_ns = v.t_ns;
  rec.type = v.type;
  rec.offset = v.offset;
  rec.payload.assign(v.payload.data(), v.payload.size());
  return true;
}

bool LogReader::next_view_checked(LogRecordView& rec) {
  while (!stopped_) {
    std::size_t avail = fill(kRecordHeaderSize);
    std::uint64_t at = offset();
    if (avail == 0) {
      if (!source_error_.empty()) report(at, at, "input damaged after the last complete record");
      stopped_ = true;
      return false;
    }
    if (avail < kRecordHeaderSize) {
      report(at, at + avail,
             "truncated record header: only " + std::to_string(avail) + " of 16 bytes");
      pos_ = end_;
      stopped_ = true;
      return false;
    }
    Header h = parse_header(buf_.data() + pos_);
    if (!plausible(h.t, h.type, h.size)) {
      std::string why;
      if (h.size < 0)
        why = "negative record size " + std::to_string(h.size);
      else if (static_cast<std::uint64_t>(h.size) > opts_.max_record)
        why = "record size " + std::to_string(h.size) + " exceeds the cap of " + std::to_string(opts_.max_record) +
              " bytes";
      else if (h.type < 0 || h.type > opts_.max_type)
        why = "implausible record type " + std::to_string(h.type);
      else {
        // Only the timestamp is off. A real log can jump (a recorder paused for a
        // long break): accept it when the next header agrees with the new time.
        std::size_t rec_len = kRecordHeaderSize + static_cast<std::size_t>(h.size);
        std::size_t a2 = fill(rec_len + kRecordHeaderSize);
        bool confirmed = a2 == rec_len;  // ends exactly after this record
        if (a2 >= rec_len + kRecordHeaderSize) {
          Header n = parse_header(buf_.data() + pos_ + rec_len);
          bool saved_have = have_last_t_;
          std::int64_t saved_t = last_t_;
          have_last_t_ = true;
          last_t_ = h.t;
          confirmed = plausible(n.t, n.type, n.size);
          have_last_t_ = saved_have;
          last_t_ = saved_t;
        }
        if (!confirmed)
          why = "record timestamp " + std::to_string(h.t) + " ns is implausible after " + std::to_string(last_t_);
      }
      if (!why.empty()) {
        if (!resync_from(at, why)) return false;
        continue;
      }
    }
    std::size_t len = kRecordHeaderSize + static_cast<std::size_t>(h.size);
    avail = fill(len);
    if (avail < len) {
      report(at, at + avail,
             "truncated record: the header announces " + std::to_string(h.size) + " payload bytes, only " +
                 std::to_string(avail - kRecordHeaderSize) + " present");
      pos_ = end_;
      stopped_ = true;
      return false;
    }
    rec.t_ns = h.t;
    rec.type = h.type;
    rec.offset = at;
    rec.payload = std::string_view(buf_.data() + pos_ + kRecordHeaderSize, static_cast<std::size_t>(h.size));
    pos_ += len;
    bool is_index = h.type == static_cast<std::int32_t>(LogType::kIndex2021);
    if (!(is_index && h.t == 0)) {
      have_last_t_ = true;
      last_t_ = h.t;
    }
    if (is_index && !opts_.deliver_index) continue;
    ++records_;
    return true;
  }
  return false;
}

bool LogReader::seekable() const { return src_->seekable(); }

void LogReader::seek(std::uint64_t off) {
  if (!seekable())
    throw Error("random access needs an uncompressed log file (gzip streams cannot seek)", name());
  src_->seek(off);
  base_ = off;
  pos_ = end_ = 0;
  eof_ = false;
  stopped_ = false;
  source_error_.clear();
  have_last_t_ = false;
}

// ---- LogWriter ---------------------------------------------------------------

LogWriter::LogWriter(const std::string& path, LogWriterOptions opts)
    : LogWriter(open_output(path, opts.out), opts.write_index) {}

LogWriter::LogWriter(std::unique_ptr<ByteSink> sink, bool write_index) : sink_(std::move(sink)), index_(write_index) {
  char h[kLogHeaderSize];
  std::memcpy(h, kLogMagic.data(), kLogMagic.size());
  put_be32(h + 12, static_cast<std::uint32_t>(kLogVersion));
  sink_->write(h, sizeof h);
}

LogWriter::~LogWriter() = default;  // without commit(), the sink discards the output

const std::string& LogWriter::name() const { return sink_->name(); }

void LogWriter::write(std::int64_t t_ns, std::int32_t type, std::string_view payload) {
  if (committed_) throw Error("write after commit", name());
  if (payload.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw Error("record payload too large for the log format: " + std::to_string(payload.size()) + " bytes", name());
  if (index_) offsets_.push_back(sink_->offset());
  char h[kRecordHeaderSize];
  put_be64(h, static_cast<std::uint64_t>(t_ns));
  put_be32(h + 8, static_cast<std::uint32_t>(type));
  put_be32(h + 12, static_cast<std::uint32_t>(payload.size()));
  sink_->write(h, sizeof h);
  sink_->write(payload.data(), payload.size());
  ++records_;
}

void LogWriter::flush() { sink_->flush(); }

void LogWriter::commit() {
  if (committed_) return;
  if (index_) {
    std::string idx = encode_index(offsets_);
    char h[kRecordHeaderSize];
    put_be64(h, 0);
    put_be32(h + 8, static_cast<std::uint32_t>(LogType::kIndex2021));
    put_be32(h + 12, static_cast<std::uint32_t>(idx.size()));
    sink_->write(h, sizeof h);
    sink_->write(idx);
  }
  sink_->commit();
  committed_ = true;
}

// ---- index ---------------------------------------------------------------------

std::string encode_index(const std::vector<std::uint64_t>& offsets) {
  // Layout: N x int64 offsets, int64 total index-record length, "INDEXED".
  std::string out(offsets.size() * 8 + kIndexTail, '\0');
  for (std::size_t i = 0; i < offsets.size(); ++i) put_be64(out.data() + 8 * i, offsets[i]);
  std::uint64_t total = kRecordHeaderSize + out.size();
  put_be64(out.data() + 8 * offsets.size(), total);
  std::memcpy(out.data() + 8 * offsets.size() + 8, kIndexMagic.data(), kIndexMagic.size());
  return out;
}

namespace {
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

void pread_full(int fd, char* p, std::size_t n, std::uint64_t off, const std::string& path) {
  while (n > 0) {
    ssize_t r = ::pread(fd, p, n, static_cast<off_t>(off));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) throw Error("cannot read the index: " + std::string(r < 0 ? std::strerror(errno) : "short read"), path);
    p += r;
    n -= static_cast<std::size_t>(r);
    off += static_cast<std::uint64_t>(r);
  }
}
}  // namespace

std::optional<std::vector<std::uint64_t>> read_index(const std::string& path, std::uint64_t max_entries) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC)};
  if (f.fd < 0) throw Error("cannot open for reading: " + std::string(std::strerror(errno)), path);
  struct stat st {};
  if (::fstat(f.fd, &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  std::uint64_t size = static_cast<std::uint64_t>(st.st_size);
  if (size < kLogHeaderSize + kRecordHeaderSize + kIndexTail) return std::nullopt;
  char head[2];
  pread_full(f.fd, head, 2, 0, path);
  if (is_gzip_magic(std::string_view(head, 2))) return std::nullopt;  // no random access into gzip
  char tail[kIndexTail];
  pread_full(f.fd, tail, kIndexTail, size - kIndexTail, path);
  if (std::memcmp(tail + 8, kIndexMagic.data(), kIndexMagic.size()) != 0) return std::nullopt;
  std::uint64_t len = get_be64(tail);
  auto bad = [&](const std::string& why) {
    return DataError("bad log index: " + why, path + ": offset " + std::to_string(size - kIndexTail));
  };
  if (len < kRecordHeaderSize + kIndexTail || len > size - kLogHeaderSize || (len - kRecordHeaderSize - kIndexTail) % 8)
    throw bad("index length " + std::to_string(len) + " does not fit the file");
  std::uint64_t start = size - len;
  char h[kRecordHeaderSize];
  pread_full(f.fd, h, sizeof h, start, path);
  Header hd = parse_header(h);
  if (hd.type != static_cast<std::int32_t>(LogType::kIndex2021) ||
      static_cast<std::uint64_t>(hd.size) != len - kRecordHeaderSize)
    throw bad("the record at offset " + std::to_string(start) + " is not the index its tail points to");
  std::uint64_t n = (len - kRecordHeaderSize - kIndexTail) / 8;
  // Every record takes at least 16 bytes: a larger count is a lie, not allocated.
  if (n > (start - kLogHeaderSize) / kRecordHeaderSize) throw bad("more entries than the file can hold");
  if (n > max_entries)
    throw DataError("the log index has " + std::to_string(n) + " entries, more than the " +
                        std::to_string(max_entries) + " this reader holds in memory",
                    path + ": offset " + std::to_string(start));
  std::vector<std::uint64_t> offsets;
  offsets.reserve(static_cast<std::size_t>(n));
  std::vector<char> chunk(64 * 1024);
  std::uint64_t pos = start + kRecordHeaderSize;
  std::uint64_t left = n * 8;
  std::uint64_t prev = 0;
  while (left > 0) {
    std::size_t k = static_cast<std::size_t>(std::min<std::uint64_t>(left, chunk.size()));
    pread_full(f.fd, chunk.data(), k, pos, path);
    for (std::size_t i = 0; i < k; i += 8) {
      std::uint64_t o = get_be64(chunk.data() + i);
      if (o < kLogHeaderSize || o + kRecordHeaderSize > start || (!offsets.empty() && o <= prev))
        throw bad("entry " + std::to_string(offsets.size()) + " = " + std::to_string(o) +
                  " is not an increasing record offset before the index");
      offsets.push_back(o);
      prev = o;
    }
    pos += k;
    left -= k;
  }
  return offsets;
}

std::uint64_t append_index(const std::string& path, std::size_t max_record) {
  {
    auto probe = open_file(path);
    char head[2];
    if (probe->read_full(head, 2) == 2 && is_gzip_magic(std::string_view(head, 2)))
      throw Error("cannot index a compressed log (an index is for random access into an uncompressed file)", path);
  }
  if (read_index(path)) throw Error("the log already has an index", path);
  std::vector<std::uint64_t> offsets;
  std::string first_damage;
  LogReaderOptions ro;
  ro.on_damage = [&](const LogDamage& d) {
    if (first_damage.empty()) first_damage = d.what + " (" + d.where() + ")";
  };
  std::uint64_t end = 0;
  {
    LogReader r(path, ro);
    LogRecordView rec;
    // The limit is checked as the offsets come: memory stays within the cap too.
    const std::size_t max_entries = max_record > kIndexTail ? (max_record - kIndexTail) / 8 : 0;
    while (r.next_view(rec)) {
      if (offsets.size() == max_entries)
        throw Error("cannot index more than " + std::to_string(max_entries) +
                        " records: the index record would exceed the " + std::to_string(max_record) +
                        "-byte record cap that readers apply",
                    path);
      offsets.push_back(rec.offset);
    }
    end = r.offset();
  }
  if (!first_damage.empty()) throw Error("cannot index a damaged log: " + first_damage, path);
  std::string idx = encode_index(offsets);
  std::string rec(kRecordHeaderSize, '\0');
  put_be64(rec.data(), 0);
  put_be32(rec.data() + 8, static_cast<std::uint32_t>(LogType::kIndex2021));
  put_be32(rec.data() + 12, static_cast<std::uint32_t>(idx.size()));
  rec += idx;
  Fd f{::open(path.c_str(), O_WRONLY | O_CLOEXEC)};
  if (f.fd < 0) throw Error("cannot open for appending: " + std::string(std::strerror(errno)), path);
  // Write at the end of what was scanned; on failure cut the file back so it
  // never ends in a half index.
  std::size_t done = 0;
  while (done < rec.size()) {
    ssize_t w = ::pwrite(f.fd, rec.data() + done, rec.size() - done, static_cast<off_t>(end + done));
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      int err = errno;
      if (::ftruncate(f.fd, static_cast<off_t>(end)) != 0) {
      }
      throw Error("cannot append the index: " + std::string(std::strerror(err)), path);
    }
    done += static_cast<std::size_t>(w);
  }
  return offsets.size();
}

}  // namespace sslkit
