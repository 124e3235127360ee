// A number given on the command line is checked as given: a negative, zero
// or NaN value that the program would otherwise have replaced by its default
// is an error naming the option (exit 2, one line), and nothing is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli_runner.hpp"

namespace {

TEST(OptionRangesCli, SentinelValuesGivenAreRefusedNotDefaulted) {
  namespace fs = std::filesystem;
  const std::string out = std::string(UBOT_BINARY_DIR) + "/option-ranges/never";
  fs::remove_all(out);
  const std::string genes = " --robot worm-4 --controller wave --genes 0.1,0.5,0.3";
  const std::pair<std::string, std::string> cases[] = {
      {"sim" + genes + " --seconds -1", "--seconds -1"},
      {"sim" + genes + " --seconds nan", "--seconds nan"},
      {"sim" + genes + " --dt -1", "--dt"},
      {"classify" + genes + " --seconds 0", "--seconds 0"},
      {"view" + genes + " --seconds -2 --out " + out + ".html", "--seconds -2"},
      {"bench --robot worm-4 --seconds -1", "--seconds -1"},
      {"evolve --robot worm-4 --algorithm bsb-pso --k -1 --out " + out, "--k -1"},
      {"evolve --robot worm-4 --algorithm spso --radius -0.5 --out " + out, "--radius"},
      {"evolve --robot worm-4 --algorithm ob-pso --seconds -1 --out " + out, "--seconds"},
      {"evolve --robot worm-4 --algorithm hybrid --novelty-generations -1 --out " + out, "--novelty-generations -1"},
      {"evolve --robot worm-4 --algorithm ob-pso --k -1 --out " + out, "--k"},
      {"evolve --robot worm-4 --algorithm map-elites --behaviour 3 --grid-bounds -1:1,-1:1 --iso-sigma -1 --out " + out,
       "--iso-sigma -1"},
      {"evolve --robot worm-4 --algorithm map-elites --behaviour 3 --grid-bounds -1:1,-1:1 --line-sigma nan --out " +
           out,
       "--line-sigma nan"},
  };
  for (const auto& [args, option] : cases) {
    const cli::Result r = cli::run(args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << args << "\n" << r.out;
    EXPECT_TRUE(cli::contains(r.out, option)) << args << "\n" << r.out;
  }
  EXPECT_FALSE(fs::exists(out)) << "a refused evolve created its directory";
  EXPECT_FALSE(fs::exists(out + ".html")) << "a refused view wrote its page";
}

}  // namespace
