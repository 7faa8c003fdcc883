#pragma once
// The three commands of ssl-logcut as library calls (the tool's main only wires
// options to these; other tools and tests call them directly).
//
//   sslkit::logcut::CutRequest req;
//   req.inputs = {"match.log.gz"};
//   req.output = "kicks.log";
//   req.cut.commands = sslkit::logcut::parse_command_list("DIRECT_FREE_YELLOW");
//   req.cut.before_ns = sslkit::logcut::parse_duration_ns("1s");
//   req.cut.until = sslkit::logcut::parse_command_list("STOP");
//   auto res = sslkit::logcut::run_cut(req);      // res.damage > 0: something was skipped
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "logcut/cutter.hpp"
#include "logcut/info.hpp"

namespace sslkit::logcut {

enum class OutputFormat { kLog, kJson, kPb };

struct CutRequest {
  std::vector<std::string> inputs;      // paths; empty or "-" = stdin. Logs (.log, .log.gz) or streams
  std::string output = "-";             // a path (.log, .log.gz, .jsonl, .pb, ...) or "-"
  std::optional<OutputFormat> format;   // overrides the name; default for "-": the first input's kind
  CutOptions cut;                       // the filters (cut.split: one numbered file per segment)
  bool use_index = true;                // seek to --from with an input's type-6 index
  // Index offsets held for seeking, at most (8 bytes each: 16 MiB, within the memory
  // bar; a log with more records, ~2.4 GB and up, is read without its index).
  std::uint64_t max_index_entries = 2u << 20;
  bool write_index = false;             // append an index to uncompressed log outputs
  int gzip_level = 6;                   // for .gz outputs
  bool progress = true;                 // progress on a terminal (lib/core/progress.hpp)
};

struct CutResult {
  CutStats stats;
  std::uint64_t damage = 0;           // damaged stretches skipped, inputs that could not be read
  std::uint64_t not_loggable = 0;     // stream payloads with no log type, left out of a log output
  std::vector<std::string> outputs;   // files written (committed)
  std::vector<std::string> seeked;    // inputs where the index was used to seek
};

// Throws UsageError for a bad request (unknown output format, --split to stdout,
// output = an input) and Error when nothing can be read; damage is counted.
CutResult run_cut(const CutRequest& req);

// Statistics of the inputs taken together (merged in time order).
LogInfo run_info(const std::vector<std::string>& inputs, bool progress = true);

// Appends the standard index to an uncompressed log; returns the records indexed.
// Refuses (Error) compressed, already indexed or damaged files.
std::uint64_t run_index(const std::string& path);

// "cut.log.gz", 3 -> "cut-003.log.gz"; the number goes before the known suffix.
std::string numbered_name(const std::string& path, int n);
// The output format a file name implies (.log, .log.gz -> log; .jsonl/.json -> json;
// .pb -> pb; also with .gz), or nullopt.
std::optional<OutputFormat> format_from_name(const std::string& path);
// "log" | "json" | "pb" (also "jsonl", "binary"); UsageError otherwise.
OutputFormat parse_output_format(const std::string& name);

}  // namespace sslkit::logcut
