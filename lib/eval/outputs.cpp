#include "eval/outputs.hpp"

#include <ostream>

#include "core/diag.hpp"

namespace sslkit::eval {

void ReportOutputs::add_options(CLI::App& app) {
  app.add_option("--json", json, "Write the full report (every kick) as JSON to FILE")->type_name("FILE");
  app.add_option("--md", md, "Write the table as Markdown to FILE")->type_name("FILE");
  app.add_option("--svg", svg, "Write a chart of rates with intervals and a field plot of shot origins")
      ->type_name("FILE");
  app.add_option("--min-rate", min_rates,
                 "Exit 1 if a goal rate is below RATE: RATE, POLICY=RATE or POLICY@OPPONENT=RATE "
                 "(0.2 or 20%); repeatable")
      ->type_name("SPEC");
  app.add_flag("-q,--quiet", quiet, "Do not print the table on stdout");
}

std::vector<MinRate> ReportOutputs::thresholds() const {
  std::vector<MinRate> out;
  for (const auto& s : min_rates) out.push_back(MinRate::parse(s));
  return out;
}

int ReportOutputs::emit(const Report& r, std::ostream& out) const {
  if (!json.empty()) write_text_atomic(json, report_json_text(r));
  if (!md.empty()) write_text_atomic(md, format_markdown(r));
  if (!svg.empty()) write_text_atomic(svg, format_svg(r));
  if (!quiet) out << format_table(r) << std::flush;
  auto fails = check_min_rates(r, thresholds());
  for (const auto& f : fails) print_error("below --min-rate: " + f);
  return fails.empty() ? 0 : 1;
}

}  // namespace sslkit::eval
