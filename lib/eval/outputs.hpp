#pragma once
// The report outputs shared by `ssl-evaluate run` and `merge`: the table on
// stdout, --json/--md/--svg files (written atomically), --min-rate thresholds.
#include <CLI/CLI.hpp>
#include <iosfwd>
#include <string>
#include <vector>

#include "eval/report.hpp"

namespace sslkit::eval {

struct ReportOutputs {
  std::string json, md, svg;            // empty: not written
  std::vector<std::string> min_rates;   // MinRate specs
  bool quiet = false;                   // no table on stdout

  // Registers --json, --md, --svg, --min-rate, --quiet on `app`.
  void add_options(CLI::App& app);
  // Parses the thresholds (UsageError early, before any work is done).
  std::vector<MinRate> thresholds() const;
  // Writes everything; returns 0, or 1 when a threshold failed (each failure
  // printed as an error on stderr). Files are written before the check.
  int emit(const Report& r, std::ostream& out) const;
};

}  // namespace sslkit::eval
