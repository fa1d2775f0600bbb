// Sweeps: independence of -j, kill and resume, shards and their merge (also through GNU
// parallel, as on a cluster), the stability example, and bad input.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include "tests/support/scenario_run.h"

namespace mocaman {
namespace {

namespace fs = std::filesystem;

std::string sweepFile(const std::string& name, const std::string& params, double duration = 1.0) {
  const std::string dir = ::testing::TempDir() + "/sweep_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/sweep.yaml";
  std::ofstream(path) << "name: " << name << "\nscenario: " << MOCAMAN_SOURCE_DIR << "/scenarios/push.yaml\n"
                      << "set: {duration_s: " << duration << "}\n"
                      << "parameters:\n"
                      << params << "metrics: [human.max_force_N, base.travel_m, stability.late_force_std_N]\n";
  return path;
}

const std::string kFourRuns =
    "  - {path: controller.admittance.behaviours.medium.damping_linear_Ns_per_m, values: [40, 80]}\n"
    "  - {path: human.stiffness_N_per_m, values: [300, 1000]}\n";

// results.csv rows without the wall-time column, sorted by run id.
std::vector<std::string> rowsOf(const std::string& results) {
  std::vector<std::string> rows;
  std::stringstream in(test::readFile(results));
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) rows.push_back(line.substr(0, line.rfind(',')));
  std::sort(rows.begin(), rows.end(), [](const std::string& a, const std::string& b) {
    return std::stoi(a.substr(0, a.find(','))) < std::stoi(b.substr(0, b.find(',')));
  });
  return rows;
}

TEST(Sweep, ResultsDoNotDependOnTheNumberOfThreads) {
  const std::string f = sweepFile("jobs", kFourRuns);
  const std::string d1 = fs::path(f).parent_path() / "j1", d2 = fs::path(f).parent_path() / "j2";
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + d1 + " -j 1 --quiet").exit_code, 0);
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + d2 + " -j 2 --quiet --trajectories").exit_code, 0);
  for (int id = 0; id < 4; ++id)  // per-run files behind the flag
    EXPECT_TRUE(fs::exists(d2 + "/runs/" + std::to_string(id) + "/trajectory.csv")) << id;
  EXPECT_FALSE(fs::exists(d1 + "/runs"));
  const auto a = rowsOf(d1 + "/results.csv"), b = rowsOf(d2 + "/results.csv");
  EXPECT_EQ(a.size(), 4u);
  EXPECT_EQ(a, b);
  // the parameters really changed the runs
  EXPECT_NE(a[0].substr(a[0].find(',', a[0].find(',', 2) + 1)), a[3].substr(a[3].find(',', a[3].find(',', 2) + 1)));
}

TEST(Sweep, PlotScriptDrawsAHeatMapPerMetric) {
  const std::string f = sweepFile("plot", kFourRuns);
  const std::string dir = fs::path(f).parent_path() / "out";
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + dir + " -j 2 --quiet").exit_code, 0);
  const std::string cmd =
      "/usr/bin/python3 " + test::src("scripts/plot_sweep.py") + " " + dir + "/results.csv >/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* m : {"human.max_force_N", "base.travel_m", "stability.late_force_std_N"}) {
    const std::string png = test::readFile(dir + "/" + m + ".png");
    ASSERT_GT(png.size(), 1000u) << m;
    EXPECT_EQ(png.substr(1, 3), "PNG") << m;
  }
  EXPECT_NE(std::system(("/usr/bin/python3 " + test::src("scripts/plot_sweep.py") + " " + dir +
                         "/results.csv --metric nope 2>/dev/null")
                            .c_str()),
            0);
}

TEST(Sweep, KilledSweepResumesWithEveryRunExactlyOnce) {
  const std::string f = sweepFile("kill", "  - {path: human.stiffness_N_per_m, linspace: [300, 1000, 8]}\n", 2.0);
  const std::string dir = fs::path(f).parent_path() / "out";
  const pid_t pid = fork();
  if (pid == 0) {
    execl(MOCAMAN_BINARY, MOCAMAN_BINARY, "sweep", f.c_str(), "-o", dir.c_str(), "-j", "1", "--quiet", (char*)nullptr);
    _exit(127);
  }
  // wait for two completed rows, then kill without warning
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (std::chrono::steady_clock::now() < deadline) {
    std::ifstream in(dir + "/results.csv");
    const long lines = std::count(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>(), '\n');
    if (lines >= 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string before = test::readFile(dir + "/results.csv");
  const auto done_before = rowsOf(dir + "/results.csv");
  ASSERT_GE(done_before.size(), 2u);
  ASSERT_LT(done_before.size(), 8u) << "the sweep finished before it was killed";
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + dir + " --resume --quiet").exit_code, 0);
  const std::string after = test::readFile(dir + "/results.csv");
  const std::string complete_before = before.substr(0, before.rfind('\n') + 1);
  EXPECT_EQ(after.compare(0, complete_before.size(), complete_before), 0) << "completed rows were rewritten";
  std::multiset<int> ids;
  for (const auto& r : rowsOf(dir + "/results.csv")) ids.insert(std::stoi(r.substr(0, r.find(','))));
  EXPECT_EQ(ids.size(), 8u);
  for (int id = 0; id < 8; ++id) EXPECT_EQ(ids.count(id), 1u) << id;
}

TEST(Sweep, MergedShardsEqualTheUnshardedSweep) {
  const std::string f = sweepFile("shards", kFourRuns);
  const fs::path base = fs::path(f).parent_path();
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + (base / "all").string() + " -j 2 --quiet").exit_code, 0);
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(test::runMocaman("sweep " + f + " --shard " + std::to_string(i) + "/2 -o " +
                               (base / ("s" + std::to_string(i))).string() + " --quiet")
                  .exit_code,
              0);
  EXPECT_EQ(rowsOf((base / "s0/results.csv").string()).size(), 2u);
  ASSERT_EQ(test::runMocaman("sweep " + f + " --merge " + (base / "s0").string() + " " + (base / "s1").string() +
                             " -o " + (base / "merged").string())
                .exit_code,
            0);
  EXPECT_EQ(rowsOf((base / "merged/results.csv").string()), rowsOf((base / "all/results.csv").string()));
}

TEST(Sweep, FourShardsThroughGnuParallelMergeToTheFullSweep) {
  ASSERT_EQ(std::system("command -v parallel >/dev/null"), 0) << "GNU parallel (Debian package 'parallel') is needed";
  const std::string f = sweepFile("parallel", kFourRuns);
  const fs::path base = fs::path(f).parent_path();
  const std::string cmd = "parallel --will-cite -j 2 " MOCAMAN_BINARY " sweep " + f + " --shard {}/4 -o " +
                          (base / "shard{}").string() + " --quiet ::: 0 1 2 3";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::string dirs;
  for (int i = 0; i < 4; ++i) dirs += " " + (base / ("shard" + std::to_string(i))).string();
  ASSERT_EQ(test::runMocaman("sweep " + f + " --merge" + dirs + " -o " + (base / "merged").string()).exit_code, 0);
  ASSERT_EQ(test::runMocaman("sweep " + f + " -o " + (base / "all").string() + " -j 2 --quiet").exit_code, 0);
  EXPECT_EQ(rowsOf((base / "merged/results.csv").string()), rowsOf((base / "all/results.csv").string()));
}

TEST(Sweep, DampingStiffnessExampleShowsTheStabilityBoundary) {
  const std::string dir = test::freshDir("sweep_example");
  ASSERT_EQ(
      test::runMocaman("sweep " + test::src("scenarios/sweeps/damping_stiffness.yaml") + " -o " + dir + " -j 2 --quiet")
          .exit_code,
      0);
  std::stringstream in(test::readFile(dir + "/results.csv"));
  std::string line;
  std::getline(in, line);
  bool unstable_low_damping_stiff_hand = false, stable_high_damping = true;
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) f.push_back(c);
    const double damping = std::stod(f[1]), stiffness = std::stod(f[2]);
    const bool stable = f[f.size() - 5] == "1";  // ..., stable, status, exit_code, git_commit, wall_time_s
    if (damping <= 10 && stiffness >= 3000 && !stable) unstable_low_damping_stiff_hand = true;
    if (damping >= 120) stable_high_damping &= stable;
  }
  EXPECT_EQ(rows, 24);
  EXPECT_TRUE(unstable_low_damping_stiff_hand);
  EXPECT_TRUE(stable_high_damping);
}

TEST(Sweep, BadInputIsExit2BeforeAnyRun) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"  - {path: controller.impedance.stifness_linear_N_per_m, values: [1, 2]}\n", "unknown field"},
      {"  - {path: human.stiffness_N_per_m, values: []}\n", "empty range"},
      {"  - {path: human.stiffness_N_per_m, linspace: [1, 2, 0]}\n", "empty range"},
      {"  - {path: human.stiffness_N_per_m, values: [stiff]}\n", "wrong type"},
  };
  for (const auto& [params, msg] : cases) {
    const std::string f = sweepFile("bad", params);
    const std::string out = fs::path(f).parent_path() / "out";
    const auto r = test::runMocaman("sweep " + f + " -o " + out);
    EXPECT_EQ(r.exit_code, 2) << params;
    EXPECT_EQ(test::countLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(msg), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out + "/results.csv")) << params;
  }
  const std::string f = sweepFile("badopt", kFourRuns);
  for (const auto& [opt, msg] :
       std::vector<std::pair<std::string, std::string>>{{"-j 0", "-j must be >= 1"},
                                                        {"--shard 2/2", "--shard I/N needs 0 <= I < N"},
                                                        {"--shard x", "expected I/N"}}) {
    const auto r = test::runMocaman("sweep " + f + " " + opt + " -o " + (fs::path(f).parent_path() / "o").string());
    EXPECT_EQ(r.exit_code, 2) << opt;
    EXPECT_NE(r.err.find(msg), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace mocaman

namespace mocaman {
namespace {

// Without a terminal: plain progress lines at the interval (here every run), --quiet none; the
// helper threads on or off give the same results; a Slurm array task finds its shard from the
// array's own numbering, 0- or 1-based.
TEST(SweepBatch, ProgressLinesThreadsPerRunAndSlurmShards) {
  const std::string f = sweepFile("batch", kFourRuns);
  const fs::path base = fs::path(f).parent_path();
  const auto lines = test::runMocaman("sweep " + f + " -o " + (base / "p").string() +
                                      " -j 2 --progress --progress-interval 1e-9 --threads-per-run 1");
  ASSERT_EQ(lines.exit_code, 0) << lines.err;
  EXPECT_NE(lines.err.find("runs 1 / 4, "), std::string::npos) << lines.err;
  EXPECT_NE(lines.err.find("runs 4 / 4, "), std::string::npos) << lines.err;
  EXPECT_EQ(lines.err.find('\r'), std::string::npos);  // plain lines, no redraw
  const auto quiet =
      test::runMocaman("sweep " + f + " -o " + (base / "q").string() + " -j 2 --quiet --threads-per-run 2");
  ASSERT_EQ(quiet.exit_code, 0) << quiet.err;
  EXPECT_EQ(quiet.err.find("runs "), std::string::npos) << quiet.err;
  EXPECT_EQ(rowsOf((base / "p/results.csv").string()), rowsOf((base / "q/results.csv").string()));

  for (int first : {0, 1}) {
    std::string dirs;
    for (int task = first; task < first + 2; ++task) {
      const std::string dir = (base / ("s" + std::to_string(first) + std::to_string(task))).string();
      const std::string env = "env SLURM_ARRAY_TASK_ID=" + std::to_string(task) +
                              " SLURM_ARRAY_TASK_MIN=" + std::to_string(first) +
                              " SLURM_ARRAY_TASK_MAX=" + std::to_string(first + 1) + " SLURM_ARRAY_TASK_COUNT=2 ";
      ASSERT_EQ(std::system((env + MOCAMAN_BINARY + " sweep " + f + " -o " + dir + " --shard slurm --quiet").c_str()),
                0);
      EXPECT_EQ(rowsOf(dir + "/results.csv").size(), 2u);
      dirs += " " + dir;
    }
    const std::string merged = (base / ("m" + std::to_string(first))).string();
    ASSERT_EQ(test::runMocaman("sweep " + f + " --merge" + dirs + " -o " + merged).exit_code, 0);
    EXPECT_EQ(rowsOf(merged + "/results.csv"), rowsOf((base / "p/results.csv").string()));
  }
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  const auto outside = test::runMocaman("sweep " + f + " -o " + (base / "x").string() + " --shard slurm");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.err.find("SLURM_ARRAY_TASK_ID is not set"), std::string::npos) << outside.err;
}

}  // namespace
}  // namespace mocaman
