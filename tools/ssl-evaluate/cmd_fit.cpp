// ssl-evaluate fit: fit an opponent defence model from SSL logs of that team defending free kicks.
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "core/cli.hpp"
#include "core/error.hpp"
#include "eval/fit.hpp"

namespace sslkit::evaluate {

Command add_fit(CLI::App& parent) {
  struct Options {
    std::vector<std::string> logs;
    std::string team, out, name, rules = "2017";
  };
  auto opt = std::make_shared<Options>();
  Command c;
  c.app = parent.add_subcommand("fit", "fit an opponent defence model from logs of that team defending free kicks");
  c.app->add_option("logs", opt->logs, "SSL log files (.log, .log.gz)")->required()->check(CLI::ExistingFile);
  c.app->add_option("--team", opt->team, "Team name as the referee sends it (case-insensitive)")->required();
  c.app->add_option("-o,--output", opt->out, "Model file to write (JSON)")->required();
  c.app->add_option("--name", opt->name, "Model name (default: the team name, lower-case)");
  c.app->add_option("--rules", opt->rules, "Rule set the model is for: 2017, div-a, div-b")->capture_default_str();
  c.app->footer("Example:\n  ssl-evaluate fit robocup2016/*.log.gz --team ER-Force -o models/er-force.json\n"
                "  ssl-evaluate run --opponents models/er-force.json --kicks 1000\n");
  c.run = [opt] {
    auto rules = RuleSet::named(opt->rules);
    if (!rules) throw UsageError("unknown rule set '" + opt->rules + "'", "--rules");
    eval::FitOptions fo;
    fo.team = opt->team;
    fo.rules = rules->name;
    fo.name = opt->name;
    if (fo.name.empty())
      for (char ch : opt->team)
        fo.name += (ch >= 'A' && ch <= 'Z') ? static_cast<char>(ch - 'A' + 'a')
                   : ((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-' || ch == '_' || ch == '.') ? ch
                                                                                                                   : '-';
    eval::SegmentScan scan = eval::scan_logs(opt->logs, opt->team, rules->field);
    eval::FitReport r = eval::fit_defense(scan, fo);
    eval::save_defense_model(r.model, opt->out);
    char line[512];
    std::snprintf(line, sizeof line,
                  "%s: %zu defended free kicks, %zu training / %zu held-out frames, %zu kicks for the reaction\n"
                  "structure: %s\nfit error (median defender position error): %.3f m held out, %.3f m training\n"
                  "reaction: delay %.2f s, %.2f m/s^2, %.2f m/s, chase %s\nwritten: %s\n",
                  fo.name.c_str(), r.segments, r.train_frames, r.heldout_frames, r.reaction_kicks, r.structure.c_str(),
                  r.heldout_median_error, r.train_median_error, r.model.defense.reaction.delay,
                  r.model.defense.reaction.acc, r.model.defense.reaction.vel, r.model.defense.reaction.chase.c_str(),
                  opt->out.c_str());
    std::cout << line;
    return 0;
  };
  return c;
}

}  // namespace sslkit::evaluate
