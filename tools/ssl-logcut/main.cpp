// ssl-logcut: inspect, slice, merge, index and convert SSL log files.
// Thin main: options -> lib/logcut (run.hpp); all logic lives there.
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/cli.hpp"
#include "core/error.hpp"
#include "logcut/run.hpp"

namespace {
constexpr const char* kExamples =
    "  ssl-logcut info match.log.gz\n"
    "  ssl-logcut cut match.log.gz --command DIRECT_FREE_YELLOW --before 1s --until STOP -o kicks.log\n"
    "  ssl-logcut cut match.log.gz --team TIGERs --command DIRECT_FREE --after 8s --split -o kick.log\n"
    "  ssl-logcut cut a.log b.log --from +60s --to +90s --type vision,referee -o part.log.gz\n"
    "  ssl-logcut cut in.jsonl -o out.pb          # convert a stream, losslessly\n"
    "  zcat match.log.gz | ssl-logcut cut --camera 0 --format json | jq .\n"
    "  ssl-logcut index match.log                 # then --from seeks\n"
    "  ssl-logcut match.log.gz --stage NORMAL_SECOND_HALF -o second.log   # 'cut' is the default\n";

// `ssl-logcut LOG ... -o OUT` means `ssl-logcut cut LOG ... -o OUT`.
std::vector<char*> with_default_command(int argc, char** argv, std::string& cut) {
  std::vector<char*> args(argv, argv + argc);
  if (argc > 1) {
    std::string first = argv[1];
    bool known = first == "info" || first == "cut" || first == "index" || first == "-h" || first == "--help" ||
                 first == "--version";
    if (!known) args.insert(args.begin() + 1, cut.data());
  }
  args.push_back(nullptr);
  return args;
}
}  // namespace

int main(int argc, char** argv) {
  namespace lc = sslkit::logcut;
  std::string cut_word = "cut";
  auto args = with_default_command(argc, argv, cut_word);
  sslkit::Tool tool(static_cast<int>(args.size()) - 1, args.data(),
                    {"ssl-logcut", "Inspect, slice, merge, index and convert SSL log files", kExamples});
  auto& app = tool.app();
  app.require_subcommand(1);

  std::vector<std::string> info_inputs;
  bool info_json = false;
  auto* info = app.add_subcommand("info", "Duration, message counts, cameras, teams, stages, restarts and goals");
  info->add_option("LOG", info_inputs, "Logs or streams (merged in time order); none or '-': stdin");
  info->add_flag("--json", info_json, "JSON for scripts instead of text");
  tool.add_progress_flags(*info);

  lc::CutRequest req;
  std::vector<std::string> o_from, o_to, o_cmd, o_until, o_stage, o_type, o_before, o_after, o_format;
  std::vector<unsigned> cameras;
  bool no_index = false;
  auto* cut = app.add_subcommand("cut", "Write the messages that pass the filters (they combine)");
  cut->add_option("LOG", req.inputs, "Logs (.log, .log.gz) or streams (.jsonl, .pb); none or '-': stdin");
  cut->add_option("-o,--output", req.output, "Output: .log, .log.gz, .jsonl, .pb, or '-' (stdout)");
  cut->add_option("--format", o_format, "Output format log|json|pb (default: from the name; for '-' the input's)")
      ->expected(1);
  cut->add_option("--from", o_from, "Start: +12.5s (from the log start), Unix seconds, or ISO time")->expected(1);
  cut->add_option("--to", o_to, "End (inclusive), same forms as --from")->expected(1);
  cut->add_option("--command", o_cmd, "Segments at these referee commands, e.g. DIRECT_FREE_YELLOW,STOP; "
                                      "DIRECT_FREE = either colour, or --team's")
      ->expected(1);
  cut->add_option("--before", o_before, "Start each command segment this early, e.g. 1s, 500ms")->expected(1);
  cut->add_option("--after", o_after, "End this long after the command (or after --until's command)")->expected(1);
  cut->add_option("--until", o_until, "End each command segment at the next of these commands, e.g. STOP")
      ->expected(1);
  cut->add_option("--stage", o_stage, "Only these stages, e.g. NORMAL_FIRST_HALF,NORMAL_SECOND_HALF")->expected(1);
  cut->add_option("--type", o_type, "Only these message types: vision,referee,tracker,legacy,...")->expected(1);
  cut->add_option("--camera", cameras, "Only vision detections of these cameras (geometry always passes)")
      ->delimiter(',');
  cut->add_option("--team", req.cut.team, "A team name from the referee messages; follows it across colour changes");
  cut->add_flag("--split", req.cut.split, "One numbered file per segment: OUT-001.log, OUT-002.log, ...");
  cut->add_flag("--no-index", no_index, "Do not seek with an input's index");
  cut->add_flag("--index", req.write_index, "Append a type-6 index to an uncompressed log output");
  cut->add_option("--gzip-level", req.gzip_level, "Compression level 1..9 for .gz outputs")
      ->check(CLI::Range(1, 9));
  tool.add_progress_flags(*cut);

  std::string index_path;
  auto* index = app.add_subcommand("index", "Append the standard index (type 6) to an uncompressed log");
  index->add_option("LOG", index_path, "The log file")->required();

  return tool.run([&]() -> int {
    if (info->parsed()) {
      auto result = lc::run_info(info_inputs);
      if (info_json)
        std::cout << lc::info_to_json(result).dump(2) << "\n";
      else
        std::cout << lc::format_info_text(result);
      return result.damage_count > 0 ? sslkit::kExitFailure : sslkit::kExitOk;
    }
    if (index->parsed()) {
      auto n = lc::run_index(index_path);
      std::cerr << "indexed " << n << " messages in " << index_path << "\n";
      return sslkit::kExitOk;
    }
    // cut: parse everything before anything is opened (exit 2 on a bad option).
    if (!o_format.empty()) req.format = lc::parse_output_format(o_format[0]);
    if (!o_from.empty()) req.cut.from = lc::parse_time_spec(o_from[0]);
    if (!o_to.empty()) req.cut.to = lc::parse_time_spec(o_to[0]);
    if (!o_cmd.empty()) req.cut.commands = lc::parse_command_list(o_cmd[0]);
    if (!o_until.empty()) req.cut.until = lc::parse_command_list(o_until[0]);
    if (!o_before.empty()) req.cut.before_ns = lc::parse_duration_ns(o_before[0]);
    if (!o_after.empty()) req.cut.after_ns = lc::parse_duration_ns(o_after[0]);
    if (!o_stage.empty()) req.cut.stages = lc::parse_stage_list(o_stage[0]);
    if (!o_type.empty()) req.cut.kinds = lc::parse_kind_list(o_type[0]);
    req.cut.cameras.assign(cameras.begin(), cameras.end());
    if (req.cut.commands.empty() && (!o_before.empty() || !o_after.empty() || !o_until.empty()))
      throw sslkit::UsageError("--before, --after and --until need --command");
    req.use_index = !no_index;
    auto res = lc::run_cut(req);
    return res.damage > 0 ? sslkit::kExitFailure : sslkit::kExitOk;
  });
}
