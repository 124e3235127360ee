// The URDF export of every catalogue robot and of a 32-module worm, read by
// an independent parser: urdfdom's check_urdf (Debian: liburdfdom-tools).
// It must parse without an error or warning and find the robot's tree: one
// root link and every other link a child once.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_runner.hpp"
#include "ubot/catalogue.hpp"
#include "ubot/export.hpp"
#include "ubot/module_description.hpp"
#include "ubot/robot.hpp"

namespace {

namespace fs = std::filesystem;

cli::Result checkUrdf(const std::string& path) { return cli::runCommand(std::string(UBOT_CHECK_URDF) + " " + path); }

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(UrdfCheck, EveryCatalogueRobotAndWorm32ParseCleanInUrdfdom) {
  const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  std::vector<std::string> names = ubot::catalogueNames();
  names.push_back("worm-32");
  const std::string dir = std::string(UBOT_BINARY_DIR) + "/urdf-check";
  fs::create_directories(dir);
  for (const std::string& name : names) {
    const ubot::Robot r = ubot::buildNamedRobot(d, name);
    const std::string path = dir + "/" + name + ".urdf";
    std::ofstream(path) << ubot::exportUrdf(r);
    const cli::Result c = checkUrdf(path);
    EXPECT_EQ(c.code, 0) << name << "\n" << c.out;
    EXPECT_TRUE(cli::contains(c.out, "Successfully Parsed XML")) << name << "\n" << c.out;
    EXPECT_FALSE(cli::contains(c.out, "Error") || cli::contains(c.out, "Warning")) << name << "\n" << c.out;
    EXPECT_EQ(count(c.out, "root Link:"), 1u) << name;
    const std::size_t links = count(ubot::exportUrdf(r), "<link ");
    EXPECT_EQ(count(c.out, "child(") - count(c.out, "child(ren)"), links - 1) << name << ": every link but the root is someone's child";
  }
}

TEST(UrdfCheck, TheCheckerRefusesABrokenExport) {
  // Without this, a checker that accepts anything would pass the test above.
  const ubot::ModuleDescription d = ubot::loadModuleDescription(ubot::defaultModuleFile());
  std::string urdf = ubot::exportUrdf(ubot::buildNamedRobot(d, "worm-4"));
  const std::size_t parent = urdf.find("<parent link=\"");
  ASSERT_NE(parent, std::string::npos);
  urdf.insert(parent + 14, "missing-");
  const std::string path = std::string(UBOT_BINARY_DIR) + "/urdf-check/broken.urdf";
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << urdf;
  EXPECT_NE(checkUrdf(path).code, 0);
}

}  // namespace
