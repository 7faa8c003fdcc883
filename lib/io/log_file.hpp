#pragma once
// The official SSL log container (.log / .log.gz), read and written as a stream.
//
//   sslkit::LogReader in("match.log.gz");           // gzip detected from the bytes
//   sslkit::LogRecord rec;
//   while (in.next(rec)) { ... rec.t_ns, rec.type, rec.payload ... }
//   if (in.damaged()) status = 1;                    // damage was reported and skipped
//
//   sslkit::LogWriter out("cut.log.gz");             // gzip because of the name; atomic
//   out.write(rec); out.commit();
//
// Layout (all big-endian): "SSL_LOG_FILE" + int32 version 1, then records of
// int64 t_ns, int32 type, int32 size and size payload bytes. Memory is bounded by
// the record size cap (default 16 MiB) whatever the file size; a size beyond the
// cap or negative is corruption and is never allocated.
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/bytes.hpp"
#include "io/gzip.hpp"
#include "io/log_record.hpp"

namespace sslkit {

// A record without its own copy of the payload (see LogReader::next_view).
struct LogRecordView {
  std::int64_t t_ns = 0;
  std::int32_t type = 0;
  std::string_view payload;
  std::uint64_t offset = 0;
};

inline constexpr std::string_view kLogMagic = "SSL_LOG_FILE";
inline constexpr std::int32_t kLogVersion = 1;
inline constexpr std::size_t kLogHeaderSize = 16;
inline constexpr std::size_t kRecordHeaderSize = 16;
inline constexpr std::size_t kDefaultMaxRecord = 16u << 20;  // 16 MiB

// One damaged stretch of a log: bytes [begin, end) of the uncompressed stream
// were not delivered (end == begin when nothing was skipped, e.g. a gzip error
// exactly at a record boundary).
struct LogDamage {
  std::string file;
  std::uint64_t begin = 0;
  std::uint64_t end = 0;
  std::string what;
  // "FILE: offset N" or "FILE: bytes N..M", for `TOOL: warning: WHAT (WHERE)`.
  std::string where() const;
};

struct LogReaderOptions {
  std::size_t max_record = kDefaultMaxRecord;  // payload size cap [bytes]
  // After damage, a candidate record header is plausible only if its timestamp is
  // within this distance of the last good record [ns]. Default one day: a random
  // 64-bit value lands there with probability ~1e-5, real logs never jump that far.
  std::int64_t resync_window_ns = 24LL * 3600 * 1000000000;
  // Types accepted as plausible. Real logs use 0..6; a little head-room keeps a
  // future type from being treated as garbage.
  std::int32_t max_type = 255;
  bool resync = true;          // false: stop at the first damage
  bool deliver_index = false;  // hand out the type-6 index record (normally skipped)
  // Called for every damage; without it, damage is printed with sslkit::warn.
  std::function<void(const LogDamage&)> on_damage;
};

class LogReader {
 public:
  // Opens a path ("-" = stdin), gzip or not. Throws DataError when the file
  // header is not an SSL log (the reader cannot guess where records start).
  explicit LogReader(const std::string& path, LogReaderOptions opts = {});
  // Reads from a source (already decompressed or not: gzip is detected here too).
  explicit LogReader(std::unique_ptr<ByteSource> src, LogReaderOptions opts = {});
  ~LogReader();
  LogReader(const LogReader&) = delete;
  LogReader& operator=(const LogReader&) = delete;

  // The next record; false at the end of the log (or at unrecoverable damage).
  bool next(LogRecord& rec);
  // The same without copying: `payload` points into the reader's buffer and stays
  // valid until the next call of next(), next_view() or seek().
  inline bool next_view(LogRecordView& rec);

  std::int32_t version() const { return version_; }
  const std::string& name() const;
  bool damaged() const { return damage_count_ > 0; }
  std::size_t damage_count() const { return damage_count_; }
  // The first damages (at most 1000 kept; damage_count() has the total).
  const std::vector<LogDamage>& damage() const { return damage_; }
  std::uint64_t records_read() const { return records_; }
  // Bytes already read from the source but not yet handed out as records.
  bool buffered() const { return end_ > pos_; }
  int poll_fd() const { return src_->poll_fd(); }
  // Offset of the next unread byte in the uncompressed stream.
  std::uint64_t offset() const { return base_ + pos_; }

  // Random access (plain uncompressed files only): the next record is read at
  // this byte offset, which should be a record start (e.g. from read_index).
  bool seekable() const;
  void seek(std::uint64_t offset);

 private:
  void init();
  std::size_t fill(std::size_t want);  // bytes available from pos_, at least want unless EOF
  bool next_view_checked(LogRecordView& rec);  // every case: damage, refills, the index
  bool plausible(std::int64_t t, std::int32_t type, std::int64_t size) const;
  bool resync_from(std::uint64_t damage_begin, const std::string& why);
  void report(std::uint64_t begin, std::uint64_t end, std::string what);

  std::unique_ptr<PeekSource> src_;
  LogReaderOptions opts_;
  std::int32_t version_ = 0;
  std::vector<char> buf_;
  std::size_t pos_ = 0, end_ = 0;
  std::uint64_t base_ = 0;  // stream offset of buf_[0]
  bool eof_ = false;
  std::string source_error_;  // e.g. a truncated gzip tail, reported with the damage
  bool have_last_t_ = false;
  std::int64_t last_t_ = 0;
  bool stopped_ = false;
  std::size_t damage_count_ = 0;
  std::vector<LogDamage> damage_;
  std::uint64_t records_ = 0;
};

struct LogWriterOptions {
  GzipOutputOptions out;     // fsync, refuse_inputs, gzip level, gzip by name
  bool write_index = false;  // append a type-6 index on commit (uncompressed outputs only)
};

class LogWriter {
 public:
  // Writes to a path ("-" = stdout), atomically, gzip'd when the name ends in .gz.
  explicit LogWriter(const std::string& path, LogWriterOptions opts = {});
  // Writes to any sink (the header is written at once).
  explicit LogWriter(std::unique_ptr<ByteSink> sink, bool write_index = false);
  ~LogWriter();
  LogWriter(const LogWriter&) = delete;
  LogWriter& operator=(const LogWriter&) = delete;

  void write(std::int64_t t_ns, std::int32_t type, std::string_view payload);
  void write(const LogRecord& rec) { write(rec.t_ns, rec.type, rec.payload); }
  void flush();
  void commit();  // appends the index if asked, then renames into place
  std::uint64_t records_written() const { return records_; }
  const std::string& name() const;

 private:
  std::unique_ptr<ByteSink> sink_;
  bool index_;
  std::vector<std::uint64_t> offsets_;  // record starts, only when index_
  std::uint64_t records_ = 0;
  bool committed_ = false;
};

// ---- index (type 6, see PROTOCOLS.md §4) ---------------------------------------

// The index payload for these record offsets: N x int64 offset, int64 length of
// the whole index record (16 + 8N + 15), "INDEXED".
std::string encode_index(const std::vector<std::uint64_t>& offsets);

// Reads the index at the end of an uncompressed log. nullopt when the file has
// none; DataError when the tail claims an index that is inconsistent, or one of
// more than max_entries offsets (8 bytes each in memory: a caller with a memory
// bound says so, and reads without the index).
std::optional<std::vector<std::uint64_t>> read_index(const std::string& path,
                                                     std::uint64_t max_entries = UINT64_MAX);

// Scans an uncompressed log and appends an index. Throws Error when the file is
// compressed, already indexed, or damaged (an index over damage would lie).
// Returns the number of records indexed.
// Also refused: an index record larger than max_record (a log of more than
// ~2 Mi records with the default cap), which readers would take for damage.
std::uint64_t append_index(const std::string& path, std::size_t max_record = kDefaultMaxRecord);

// Big-endian helpers (the container's byte order). Inline: called three times per record.
inline void put_be64(char* p, std::uint64_t v) {
  v = __builtin_bswap64(v);
  std::memcpy(p, &v, 8);
}
inline void put_be32(char* p, std::uint32_t v) {
  v = __builtin_bswap32(v);
  std::memcpy(p, &v, 4);
}
inline std::uint64_t get_be64(const char* p) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  return __builtin_bswap64(v);
}
inline std::uint32_t get_be32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return __builtin_bswap32(v);
}

// The common case inline (a cut of a raw log spends most of its own time here):
// a whole record already in the buffer whose header passes the same checks as
// plausible() with a previous record known. Anything else (a refill, the index,
// Qt's null size, damage) takes the full path.
inline bool LogReader::next_view(LogRecordView& rec) {
  const std::size_t avail = end_ - pos_;
  if (have_last_t_ && !stopped_ && avail >= kRecordHeaderSize) {
    const char* p = buf_.data() + pos_;
    const auto t = static_cast<std::int64_t>(get_be64(p));
    const auto type = static_cast<std::int32_t>(get_be32(p + 8));
    const auto size = static_cast<std::int32_t>(get_be32(p + 12));
    const std::uint64_t dt = t > last_t_ ? static_cast<std::uint64_t>(t) - static_cast<std::uint64_t>(last_t_)
                                         : static_cast<std::uint64_t>(last_t_) - static_cast<std::uint64_t>(t);
    if (size >= 0 && static_cast<std::size_t>(size) <= opts_.max_record &&
        avail - kRecordHeaderSize >= static_cast<std::size_t>(size) && type >= 0 && type <= opts_.max_type &&
        type != static_cast<std::int32_t>(LogType::kIndex2021) &&
        dt <= static_cast<std::uint64_t>(opts_.resync_window_ns)) {
      rec.t_ns = t;
      rec.type = type;
      rec.offset = base_ + pos_;
      rec.payload = std::string_view(p + kRecordHeaderSize, static_cast<std::size_t>(size));
      pos_ += kRecordHeaderSize + static_cast<std::size_t>(size);
      // The next header is a few hundred bytes on, past what the hardware prefetcher
      // guesses; asking for it now hides the miss behind the caller's work.
      __builtin_prefetch(buf_.data() + pos_);
      last_t_ = t;
      ++records_;
      return true;
    }
  }
  return next_view_checked(rec);
}

}  // namespace sslkit
