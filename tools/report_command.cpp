// ubot report: one HTML page of plots and 3-D replays of experiments written
// by ubot evolve (docs/report.md).
#include "report_command.hpp"

#include <cstdio>

#include "search/file_io.hpp"
#include "ubot/html_report.hpp"

namespace tools {

void addReportCommand(CLI::App& app, ReportOptions& o) {
  CLI::App* c = app.add_subcommand("report", "Write one self-contained HTML page of experiments written by ubot "
                                             "evolve: convergence, generations to a threshold, final bests, "
                                             "statistics, behaviour space, 3-D replays of each run's best gait");
  c->footer("The page opens from disk without a network (docs/report.md).\n"
            "Example: ubot report bsb-b1 ob-b1 --out report.html --threshold 3");
  c->add_option("dirs", o.dirs, "Experiment directories (ubot evolve --out)")->required();
  c->add_option("--out", o.out, "HTML file to write")->required();
  c->add_option("--threshold", o.threshold, "Distance in m for 'generations until reached'")->capture_default_str();
  c->add_option("--top", o.top, "Results per run in the table's diversity figure")->capture_default_str();
  c->add_option("--points", o.points, "Results per run in the behaviour-space plots")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
  c->add_flag("--patterns", o.patterns,
              "Colour the behaviour-space points by locomotion pattern: re-simulates each run's best "
              "--pattern-top results (about 0.1 s each for 10 s episodes of worm-8), so off by default");
  c->add_option("--pattern-top", o.pattern_top, "Results per run classified with --patterns")
      ->capture_default_str()
      ->check(CLI::Range(1, 100000));
}

int runReport(const ReportOptions& o) {
  ubot::ReportOptions r;
  r.dirs = o.dirs;
  r.threshold = o.threshold;
  r.top = o.top;
  r.behaviour_points = static_cast<std::size_t>(o.points);
  r.patterns = o.patterns;
  r.pattern_top = static_cast<std::size_t>(o.pattern_top);
  const std::string html = ubot::reportHtml(r);
  ubot::search::writeFileAtomically(o.out, html);
  std::printf("wrote %s (%.1f MB)\n", o.out.c_str(), html.size() / 1e6);
  return 0;
}

}  // namespace tools
