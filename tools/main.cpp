// ubot: evolve, simulate and validate UBot locomotion.
#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>

#include "bench_command.hpp"
#include "classify_command.hpp"
#include "coevolve_command.hpp"
#include "commands.hpp"
#include "crosscheck_command.hpp"
#include "evolve_command.hpp"
#include "bench/peers/peer_oracle.hpp"
#include "mpi_ranks.hpp"
#include "patterns_command.hpp"
#include "report_command.hpp"
#include "reproduce_command.hpp"
#include "search/file_io.hpp"
#include "stats_command.hpp"
#include "ubot/module_description.hpp"

int main(int argc, char** argv) {
  std::unique_ptr<tools::MpiRanks> ranks;
  try {
    ranks = std::make_unique<tools::MpiRanks>(&argc, &argv);
  } catch (const ubot::InputError& e) {
    std::cerr << "ubot: error: " << e.what() << "\n";
    return 2;
  }
  bench::registerPeerEpisodeEngines();  // --engine mujoco|bullet
  CLI::App app{"ubot: simulate and evolve locomotion of UBot modular robots.\n"
               "Run 'ubot COMMAND --help' for a command's options."};
  app.name("ubot");
  app.require_subcommand(1);
  tools::SimOptions sim;
  tools::addSimCommand(app, sim);
  tools::DrawOptions draw;
  tools::addDrawCommand(app, draw);
  tools::ExportOptions exporting;
  tools::addExportCommand(app, exporting);
  tools::CrosscheckOptions crosscheck;
  tools::addCrosscheckCommand(app, crosscheck);
  tools::EvolveArguments evolve;
  tools::addEvolveCommand(app, evolve);
  tools::StatsOptions stats;
  tools::addStatsCommand(app, stats);
  tools::ClassifyOptions classify;
  tools::addClassifyCommand(app, classify);
  tools::PatternsOptions patterns;
  tools::addPatternsCommand(app, patterns);
  tools::ReportOptions report;
  tools::addReportCommand(app, report);
  tools::ViewOptions view;
  tools::addViewCommand(app, view);
  tools::ReproduceArguments reproduce;
  tools::addReproduceCommand(app, reproduce);
  tools::CoevolveArguments coevolve;
  tools::addCoevolveCommand(app, coevolve);
  tools::BenchOptions bench;
  tools::addBenchCommand(app, bench);
  // An unknown command word: say which ones there are.
  if (argc > 1 && argv[1][0] != '-') {
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
      known = known || sub->get_name() == argv[1];
      names += (names.empty() ? "" : ", ") + sub->get_name();
    }
    if (!known) {
      std::cerr << "ubot: error: unknown command '" << argv[1] << "'; allowed: " << names << " (see 'ubot --help')\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "ubot: error: " << e.what() << " (see 'ubot --help')\n";
    return 2;
  }
  try {
    if (ranks->shared() && !app.got_subcommand("evolve") && !app.got_subcommand("reproduce"))
      throw ubot::InputError("only evolve and reproduce run on several MPI ranks; run this command without mpirun");
    if (app.got_subcommand("sim")) return tools::runSim(sim);
    if (app.got_subcommand("draw")) return tools::runDraw(draw);
    if (app.got_subcommand("export")) return tools::runExport(exporting);
    if (app.got_subcommand("crosscheck")) return tools::runCrosscheck(crosscheck);
    if (app.got_subcommand("evolve")) return tools::runEvolve(evolve, *ranks);
    if (app.got_subcommand("stats")) return tools::runStats(stats);
    if (app.got_subcommand("classify")) return tools::runClassify(classify);
    if (app.got_subcommand("patterns")) return tools::runPatterns(patterns);
    if (app.got_subcommand("report")) return tools::runReport(report);
    if (app.got_subcommand("view")) return tools::runView(view);
    if (app.got_subcommand("reproduce")) return tools::runReproduce(reproduce, *ranks);
    if (app.got_subcommand("bench")) return tools::runBench(bench);
    if (app.got_subcommand("coevolve")) return tools::runCoevolve(coevolve);
  } catch (const ubot::InputError& e) {
    std::cerr << "ubot: error: " << e.what() << "\n";
    return ranks->fail(2);
  } catch (const ubot::search::WriteError& e) {
    std::cerr << "ubot: error: " << e.what() << "\n";
    return ranks->fail(1);
  } catch (const std::exception& e) {
    std::cerr << "ubot: internal error: " << e.what() << "\n";
    return ranks->fail(1);
  }
  return 0;
}
