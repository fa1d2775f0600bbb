// `mocaman run` on bad input: exit 2, one line naming file:line and field, nothing written.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "tests/support/test_paths.h"

namespace mocaman {
namespace {

namespace fs = std::filesystem;

// A scenario text with `replace` substituted for `find` in a minimal valid scenario.
std::string scenarioWith(const std::string& name, const std::string& body) {
  const std::string dir = ::testing::TempDir() + "/cli_run_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/scenario.yaml";
  std::ofstream(path) << body;
  return path;
}

const std::string kHeader = "name: t\nmodel: " MOCAMAN_SOURCE_DIR "/sim/tasks/painting/painting_cell.xml\n";

struct BadCase {
  const char* name;
  std::string body;
  const char* must_contain;
};

TEST(CliRun, BadInputIsOneLineExit2AndWritesNothing) {
  const std::vector<BadCase> cases = {
      {"malformed", kHeader + "duration_s: [1,\n", "malformed YAML"},
      {"unknown_key", kHeader + "duration_s: 1\ndurration: 2\n", ":4: field 'durration': unknown field"},
      {"wrong_type", kHeader + "duration_s: long\n", ":3: field 'duration_s': wrong type"},
      {"negative_duration", kHeader + "duration_s: -1\n", "field 'duration_s': must be > 0"},
      {"nan_duration", kHeader + "duration_s: .nan\n", "field 'duration_s': must be finite"},
      {"unknown_button", kHeader + "duration_s: 1\nhuman:\n  script:\n    - press: {button: 5}\n",
       ":6: field 'human.script.0.press.button': unknown button 5"},
      {"unknown_path", kHeader + "duration_s: 1\nhuman:\n  script:\n    - trace: {path: path9}\n",
       ":6: field 'human.script.0.trace.path': unknown path 'path9'"},
      {"missing_model", "name: t\nmodel: nowhere.xml\nduration_s: 1\n", "field 'model': cannot open"},
      {"step_in_the_past",
       kHeader + "duration_s: 5\nhuman:\n  script:\n    - wait: {duration_s: 1, at_s: 2}\n    - wait: {duration_s: 1, "
                 "at_s: 1}\n",
       ":7: field 'human.script.1.at_s': step in the past"},
      {"unknown_metric", kHeader + "duration_s: 1\nexpect:\n  paint.path3.coverage: {min: 1}\n",
       "field 'expect.paint.path3.coverage': unknown metric"},
  };
  for (const BadCase& c : cases) {
    const std::string path = scenarioWith(c.name, c.body);
    const std::string out = fs::path(path).parent_path().string() + "/out";
    const auto r = test::runMocaman("run " + path + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << c.name << ": " << r.err;
    EXPECT_EQ(test::countLines(r.err), 1) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.must_contain), std::string::npos) << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.name == std::string("missing_model") ? "nowhere.xml" : path), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out)) << c.name;
  }
}

TEST(CliRun, UnknownSetPathAndBadSetValueAreErrors) {
  const std::string path = scenarioWith("set", kHeader + "duration_s: 0.1\n");
  auto r = test::runMocaman("run " + path + " -o /tmp/never --set controller.impedance.stifness_linear_N_per_m=3");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("controller.impedance.stifness_linear_N_per_m': unknown field"), std::string::npos) << r.err;
  r = test::runMocaman("run " + path + " -o /tmp/never --set duration_s");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--set duration_s: expected KEY=VALUE"), std::string::npos) << r.err;
}

TEST(CliRun, ExistingResultsAreNotMixedWithoutForce) {
  const std::string path = scenarioWith("existing", kHeader + "duration_s: 0.05\n");
  const std::string out = fs::path(path).parent_path().string() + "/out";
  ASSERT_EQ(test::runMocaman("run " + path + " -o " + out + " --quiet").exit_code, 0);
  const auto before = fs::last_write_time(out + "/trajectory.csv");
  auto r = test::runMocaman("run " + path + " -o " + out + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("holds earlier results"), std::string::npos) << r.err;
  EXPECT_EQ(fs::last_write_time(out + "/trajectory.csv"), before);
  EXPECT_EQ(test::runMocaman("run " + path + " -o " + out + " --quiet --force").exit_code, 0);
}

}  // namespace
}  // namespace mocaman
