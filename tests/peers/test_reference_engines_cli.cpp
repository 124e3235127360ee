// `--engine mujoco|bullet` in ubot sim and ubot evolve: a reference engine as
// the oracle gives the same episodes as `ubot bench --peers` runs in it (every
// bit of the distance), an experiment records its engine, is the same at any
// thread count, its results re-simulate to their objectives, and it resumes
// only in its own engine. A peer not built into this ubot says how to get it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../cli_process.hpp"
#include "../cli_runner.hpp"
#include "../same_files.hpp"

namespace {

using cli::contains;

struct Peer {
  std::string name;
  bool built;
};

const std::vector<Peer> kPeers = {{"mujoco", UBOT_HAVE_MUJOCO}, {"bullet", UBOT_HAVE_BULLET}};

std::string geneText(const nlohmann::json& row) {
  std::ostringstream s;
  s.precision(17);
  for (std::size_t i = 0; i < row.size(); ++i) s << (i ? "," : "") << row[i].get<double>();
  return s.str();
}

nlohmann::json simJson(const std::string& args) {
  const cli::Result r = cli::run("sim " + args + " --json");
  EXPECT_EQ(r.code, 0) << r.out;
  return nlohmann::json::parse(r.out);
}

TEST(ReferenceEngines, SimGivesTheBenchsPeerEpisodesBitForBit) {
  const cli::Result bench =
      cli::run("bench --peers --robot worm-4 --batch 3 --seconds 2 --repetitions 1 --threads 2 --json");
  ASSERT_EQ(bench.code, 0) << bench.out;
  const auto b = nlohmann::json::parse(bench.out);
  for (const Peer& p : kPeers) {
    SCOPED_TRACE(p.name);
    if (!p.built) continue;  // the error case is BadChoicesGetExitTwo's
    const auto& distances = b["engines"][p.name]["distances_m"];
    ASSERT_EQ(distances.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      const auto s = simJson("--robot worm-4 --controller two-joint-wave --seconds 2 --engine " + p.name +
                             " --genes=" + geneText(b["genes"][i]));
      EXPECT_EQ(s["engine"], p.name);
      ASSERT_EQ(s["cog"].size(), 2u);  // sampled at 1 s and 2 s without disturbing the episode
      EXPECT_EQ(s["distance"].get<double>(), distances[i].get<double>()) << "robot " << i;
      // And it is not our engine's episode.
      const auto ours = simJson("--robot worm-4 --controller two-joint-wave --seconds 2 --genes=" +
                                geneText(b["genes"][i]));
      EXPECT_NE(ours["distance"].get<double>(), s["distance"].get<double>());
    }
  }
}

// The first result row's genes (p1..p4) and objective, as the CSV has them.
std::pair<std::string, std::string> bestRow(const std::string& csv) {
  std::istringstream in(cli::readFile(csv));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> cells;
  std::stringstream cs(row);
  for (std::string c; std::getline(cs, c, ',');) cells.push_back(c);
  EXPECT_GE(cells.size(), 8u) << row;
  return {cells[4] + "," + cells[5] + "," + cells[6] + "," + cells[7], cells[3]};
}

TEST(ReferenceEngines, EvolveRecordsItsEngineAndResumesOnlyInIt) {
  const std::string args =
      "evolve --robot worm-4 --controller two-joint-wave --algorithm ob-pso --particles 4 --generations 2 "
      "--runs 1 --seconds 1 ";
  for (const Peer& p : kPeers) {
    SCOPED_TRACE(p.name);
    if (!p.built) continue;
    const std::string one = cli::freshTempDir("ref-" + p.name + "-1"), two = cli::freshTempDir("ref-" + p.name + "-2");
    const cli::Result r = cli::run(args + "--engine " + p.name + " --threads 1 --out " + one);
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_TRUE(contains(r.out, "in " + p.name)) << r.out;
    ASSERT_EQ(cli::run(args + "--engine " + p.name + " --threads 2 --out " + two).code, 0);
    cli::expectSameFiles(one, two);
    const auto e = nlohmann::json::parse(cli::readFile(one + "/experiment.json"));
    EXPECT_EQ(e["options"]["engine"], p.name);
    EXPECT_EQ(e["episode"]["engine"], p.name);
    const auto [genes, objective] = bestRow(one + "/run-000-results.csv");
    const auto s = simJson("--robot worm-4 --controller two-joint-wave --seconds 1 --engine " + p.name +
                           " --genes=" + genes);
    EXPECT_EQ(s["distance"].get<double>(), std::stod(objective));
    const cli::Result other = cli::run("evolve --resume " + one + " --engine ubot");
    EXPECT_EQ(other.code, 2) << other.out;
    EXPECT_TRUE(contains(other.out, "--engine ubot conflicts with")) << other.out;
    EXPECT_EQ(cli::run("evolve --resume " + one + " --engine " + p.name).code, 0);
  }
  // An experiment in our engine records none, as before reference engines.
  const std::string ours = cli::freshTempDir("ref-ubot");
  ASSERT_EQ(cli::run(args + "--out " + ours).code, 0);
  const auto e = nlohmann::json::parse(cli::readFile(ours + "/experiment.json"));
  EXPECT_FALSE(e["options"].contains("engine"));
  EXPECT_FALSE(e["episode"].contains("engine"));
  const cli::Result to_peer = cli::run("evolve --resume " + ours + " --engine mujoco");
  EXPECT_EQ(to_peer.code, 2) << to_peer.out;
}

// `ubot crosscheck --reference mujoco` (scenario 4): its distances are
// `ubot sim`'s, in MuJoCo and in ours, bit for bit.
TEST(ReferenceEngines, CrosscheckAgainstMujocoIsTheSimEpisodes) {
  const std::string args = "crosscheck --reference mujoco --robot worm-2 --controller wave --count 3 --seconds 2 --json";
  const cli::Result r = cli::run(args);
  if (!UBOT_HAVE_MUJOCO || !UBOT_HAVE_BULLET) {  // the cross-check is built with Bullet; MuJoCo is the reference
    EXPECT_EQ(r.code, 2) << r.out;
    return;
  }
  ASSERT_EQ(r.code, 0) << r.out;
  const auto g = nlohmann::json::parse(r.out).at("gaits");
  EXPECT_EQ(g.at("reference"), "mujoco");
  EXPECT_EQ(g.at("ours_vs_mujoco").at("n").get<int>(), 3);
  ASSERT_EQ(g.at("runs").size(), 3u);
  for (const auto& run : g.at("runs")) {
    const std::string sim = "--robot worm-2 --controller wave --seconds 2 --genes=" + geneText(run.at("genes"));
    EXPECT_EQ(simJson(sim + " --engine mujoco")["distance"].get<double>(), run.at("mujoco").get<double>());
    EXPECT_EQ(simJson(sim)["distance"].get<double>(), run.at("ours").get<double>());
    EXPECT_EQ(simJson(sim + " --engine mujoco --dt 0.0005")["distance"].get<double>(),
              run.at("mujoco_half").get<double>());
  }
  const cli::Result text = cli::run("crosscheck --reference mujoco --robot worm-2 --controller wave --count 3 --seconds 1");
  EXPECT_TRUE(contains(text.out, "ours vs MuJoCo")) << text.out;
  EXPECT_FALSE(contains(text.out, "1. Model identity")) << text.out;
}

// ubot coevolve in a reference engine: its best configuration replays its
// recorded distance in that engine (and another in ours); not built, exit 2.
TEST(ReferenceEngines, CoevolveInAPeerReplaysInThatPeer) {
  const std::string dir = cli::freshTempDir("ref-coevolve");
  const cli::Result r = cli::run("coevolve --population 3 --offspring 3 --particles 4 --inner-generations 2 "
                                 "--seconds 1 --min-modules 2 --max-modules 5 --seed 2 --generations 1 "
                                 "--engine mujoco --out " + dir);
  if (!UBOT_HAVE_MUJOCO) {
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_TRUE(contains(r.out, "not built into this ubot")) << r.out;
    return;
  }
  ASSERT_EQ(r.code, 0) << r.out;
  std::istringstream in(cli::readFile(dir + "/best.csv"));
  std::string header, row;
  std::getline(in, header);
  std::getline(in, row);
  std::vector<std::string> c;  // rank,id,generation,file,modules,locomotive_joints,distance,code,p1,p2,p3
  std::stringstream cs(row);
  for (std::string cell; std::getline(cs, cell, ',');) c.push_back(cell);
  ASSERT_EQ(c.size(), 11u) << row;
  const std::string replay = "--robot " + dir + "/best-001.json --seconds 1 --genes=" + c[8] + "," + c[9] + "," + c[10];
  EXPECT_EQ(simJson(replay + " --engine mujoco")["distance"].get<double>(), std::stod(c[6]));
  EXPECT_NE(simJson(replay)["distance"].get<double>(), std::stod(c[6]));
  EXPECT_EQ(nlohmann::json::parse(cli::readFile(dir + "/coevolution.json"))["options"]["engine"], "mujoco");
}

TEST(ReferenceEngines, BadChoicesGetExitTwo) {
  const std::string sim = "sim --robot worm-4 --controller wave --seconds 1 --genes=-0.3,1.2,0.9 ";
  const cli::Result unknown = cli::run(sim + "--engine ode");
  EXPECT_EQ(unknown.code, 2);
  EXPECT_TRUE(contains(unknown.out, "--engine 'ode': allowed ubot, mujoco, bullet")) << unknown.out;
  for (const Peer& p : kPeers) {
    SCOPED_TRACE(p.name);
    if (!p.built) {
      const cli::Result r = cli::run(sim + "--engine " + p.name);
      EXPECT_EQ(r.code, 2);
      EXPECT_TRUE(contains(r.out, "not built into this ubot; install it (Debian:")) << r.out;
      continue;
    }
    const cli::Result in_float = cli::run(sim + "--engine " + p.name + " --precision float");
    EXPECT_EQ(in_float.code, 2);
    EXPECT_TRUE(contains(in_float.out, "a reference engine runs in double")) << in_float.out;
    const cli::Result poses = cli::run(sim + "--engine " + p.name + " --trajectory /tmp/ubot-ref-poses.csv");
    EXPECT_EQ(poses.code, 2);
    EXPECT_TRUE(contains(poses.out, "--trajectory: only with --engine ubot")) << poses.out;
    EXPECT_FALSE(std::filesystem::exists("/tmp/ubot-ref-poses.csv"));
  }
}

}  // namespace
