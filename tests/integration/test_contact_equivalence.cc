// The collision filter changes no contact: the reference scenarios (tests/golden), the wall and
// reach cases and the fault matrix, each run with the shipped (filtered) model and with the same
// model testing all body pairs (withAllPairs), write byte-identical trajectories (every step) and
// events (contacts and reflexes included).
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <thread>

#include "sim/runner/validate.h"
#include "sim/world/contact_filter.h"
#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

struct Case {
  std::string name, scenario;
  ScenarioOverrides ov;
};

std::vector<Case> cases() {
  std::vector<Case> all;
  std::ifstream list(test::src("tests/golden/scenarios.txt"));
  for (std::string name, rate; list >> name;) {
    if (name[0] == '#') {
      std::getline(list, rate);
      continue;
    }
    list >> rate;
    all.push_back({name, "scenarios/" + name + ".yaml", {}});
  }
  for (const char* gains : {"default", "steering"}) {
    Case c{std::string("wall_") + gains, "tests/scenarios/walk_into_wall.yaml", {}};
    c.ov.gains = test::src(std::string("scenarios/gains/") + gains + ".yaml");
    all.push_back(c);
  }
  all.push_back({"reach", "tests/scenarios/pull_out_of_reach.yaml", {}});
  const char* faults[] = {"ft_dropout",
                          "ft_nan",
                          "ft_saturation, channel: 2",
                          "ft_bias, magnitude: 3.0",
                          "ft_noise_burst, magnitude: 2.0",
                          "board_loss",
                          "board_duplicate",
                          "button_stuck, button: 2",
                          "board_disconnect",
                          "odometry_dropout",
                          "command_loss",
                          "base_delay_spike, extra_periods: 5"};
  for (const char* f : faults)
    for (double at : {9.0, 30.0}) {
      Case c{std::string("fault_") + f + "@" + std::to_string(static_cast<int>(at)), "scenarios/painting.yaml", {}};
      c.ov.set = {"duration_s=" + std::to_string(at + 3.0),
                  "faults=[{kind: " + std::string(f) + ", at_s: " + std::to_string(at) + ", duration_s: 0.5}]"};
      all.push_back(c);
    }
  return all;
}

// Runs the case with `model` into dir; returns its trajectory (every step) and events.
std::string runWith(const Case& c, const mjModel* model, const std::string& dir) {
  ScenarioOverrides ov = c.ov;
  ov.log_rate_hz = 1000;
  const Scenario sc = loadScenario(test::src(c.scenario), ov);
  prepareOutputDir(dir, true);
  RunOptions opt;
  opt.output_dir = dir;
  opt.compiled = model;
  Run(sc, opt).execute();
  return test::readFile(dir + "/trajectory.csv") + "\n--- events ---\n" + test::readFile(dir + "/events.csv");
}

TEST(ContactEquivalence, FilteredAndAllPairsModelsGiveByteIdenticalRuns) {
  const std::vector<Case> all = cases();
  ASSERT_GE(all.size(), 4u + 3u + 24u);
  struct Outcome {
    bool same = false, contact = false, robot = false;
    int excludes = -1;
    size_t bytes = 0;
  };
  std::vector<Outcome> out(all.size());
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i; (i = next++) < all.size();) {
      Scenario sc = loadScenario(test::src(all[i].scenario), all[i].ov);
      const MjModelPtr model = checkScenario(sc);
      // No ASSERT here: it would end this worker thread and leave its remaining cases unrun.
      out[i].robot = sc.world.robot;
      out[i].excludes = model->nexclude;
      const MjModelPtr every = withAllPairs(model.get());
      const std::string dir = test::freshDir("equiv_" + std::to_string(i));
      const std::string filtered = runWith(all[i], model.get(), dir + "_filtered");
      out[i].same = filtered == runWith(all[i], every.get(), dir + "_all");
      out[i].contact = filtered.find(",contact,") != std::string::npos;
      out[i].bytes = filtered.size();
      std::filesystem::remove_all(dir + "_filtered");
      std::filesystem::remove_all(dir + "_all");
    }
  };
  std::thread a(worker), b(worker);
  a.join();
  b.join();
  int contacts = 0;
  for (size_t i = 0; i < all.size(); ++i) {
    SCOPED_TRACE(all[i].name);
    EXPECT_GT(out[i].bytes, 1000u);
    // The robot's model carries its excludes; the worker alone (robot: none) has none to drop.
    if (out[i].robot)
      EXPECT_GT(out[i].excludes, 0);
    else
      EXPECT_EQ(out[i].excludes, 0);
    EXPECT_TRUE(out[i].same);
    contacts += out[i].contact;
  }
  EXPECT_GE(contacts, 2);  // the wall cases touch: contacts are compared, not only their absence
}

}  // namespace
}  // namespace mocaman
