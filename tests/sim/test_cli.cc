// The mocaman program: `model-info` (summary on a good model; one stderr line and exit 2 on bad
// ones), `--version`, and help with exit 2 when no subcommand is given.
#include <gtest/gtest.h>

#include <mujoco/mujoco.h>

#include <fstream>

#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

TEST(CliModelInfo, PrintsTheSceneSummary) {
  const auto r = test::runMocaman("model-info " + test::scenePath());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("panda_joint4"), std::string::npos);
  EXPECT_NE(r.out.find("overview"), std::string::npos);
  EXPECT_NE(r.out.find("total mass"), std::string::npos);
}

TEST(CliModelInfo, MissingFileIsOneLineAndExit2) {
  const auto r = test::runMocaman("model-info /nonexistent/robot.xml");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("/nonexistent/robot.xml"), std::string::npos);
}

TEST(CliModelInfo, MalformedXmlIsOneLineAndExit2) {
  const std::string path = ::testing::TempDir() + "/malformed.xml";
  std::ofstream(path) << "<mujoco><worldbody><body name='a'><geom type='sphere' size='0.1'></worldbody>";
  const auto r = test::runMocaman("model-info " + path);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(test::countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find(path), std::string::npos);
}

}  // namespace
}  // namespace mocaman

namespace mocaman {
namespace {

TEST(Cli, VersionNamesTheProjectAndMuJoCo) {
  const test::CommandResult r = test::runMocaman("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out.rfind("mocaman ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("MuJoCo " + std::string(mj_versionString())), std::string::npos) << r.out;
}

TEST(Cli, NoSubcommandPrintsHelpAndExits2) {
  const test::CommandResult r = test::runMocaman("");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("Usage:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("run"), std::string::npos);
}

}  // namespace
}  // namespace mocaman
