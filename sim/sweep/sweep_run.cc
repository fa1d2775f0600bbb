#include "sim/sweep/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <set>
#include <sstream>
#include <thread>

#include "sim/io/atomic_file.h"
#include "sim/io/output_dir.h"
#include "sim/runner/exit_codes.h"
#include "sim/runner/run.h"
#include "sim/runner/validate.h"
#include "sim/tasks/task_factory.h"
#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

// Existing result rows by run id (each line as written).
std::map<int, std::string> readResults(const std::string& path, const std::string& header) {
  std::map<int, std::string> rows;
  std::ifstream in(path);
  if (!in) return rows;
  std::string first;
  std::getline(in, first);
  if (first + "\n" != header) throw std::runtime_error(path + ": its columns differ from this sweep's");
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    rows[std::stoi(line.substr(0, line.find(',')))] = line;
  }
  return rows;
}

// A killed sweep can leave half a row at the end: cut it off before appending.
void dropIncompleteLastLine(const std::string& path) {
  namespace fs = std::filesystem;
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.empty() || text.back() == '\n') return;
  fs::resize_file(path, text.rfind('\n') + 1);
}

}  // namespace

namespace {

// The runs of this shard. Their scenarios are parsed again when each starts: a parsed scenario
// keeps its whole resolved YAML tree (a few hundred kB), and holding every run's would grow the
// process with the size of the sweep.
struct ShardRuns {
  YAML::Node base;  // the scenario file's tree, cloned for each run
  std::vector<int> ids;
  std::string first_model;  // the first run's model, compiled once and shared by runs that use it
};

Scenario parseRun(const SweepSpec& spec, const YAML::Node& base, const SweepRunSpec& r) {
  ScenarioOverrides ov;
  ov.set = r.set;
  return parseScenario(YAML::Clone(base), spec.scenario, ov);
}

// Parses every run of this shard and checks the model-dependent names once, on the first run,
// so a bad sweep fails before anything runs or is written.
ShardRuns validateShard(const SweepSpec& spec, const std::vector<SweepRunSpec>& all, const SweepOptions& opt) {
  ShardRuns shard;
  shard.base = loadYamlFile(spec.scenario);
  std::unique_ptr<Scenario> probe;
  for (const SweepRunSpec& r : all) {
    if (r.id % opt.shards != opt.shard) continue;
    try {
      Scenario sc = parseRun(spec, shard.base, r);
      if (!probe) probe = std::make_unique<Scenario>(std::move(sc));
      shard.ids.push_back(r.id);
    } catch (const std::exception& e) {
      std::string what;
      for (size_t k = 0; k < spec.parameters.size(); ++k)
        what += (k ? ", " : "") + spec.parameters[k].path + "=" + r.values[k];
      throw ConfigError(spec.file + ": run " + std::to_string(r.id) + " (" + what + "): " + e.what());
    }
  }
  if (!probe) throw ConfigError(spec.file + ": this shard has no runs");
  shard.first_model = probe->world.model_path;
  const MjModelPtr model = checkScenario(*probe);
  const World world(probe->world, model.get());
  const std::vector<std::string> known = RunMetrics::names(*probe, world, *makeTask(probe->task, world));
  for (const std::string& m : spec.metrics)
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw ConfigError(spec.file + ": field 'metrics': unknown metric '" + m + "'");
  return shard;
}

// Creates results.csv (or, resuming, repairs it) and returns the run ids already in it.
std::set<int> openResults(const std::string& results, const std::string& header, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  if (fs::exists(results) && !opt.resume && !opt.force)
    throw std::runtime_error(results + ": exists (use --resume to continue it, --force to start over)");
  fs::create_directories(opt.output_dir);
  std::set<int> done;
  if (opt.resume && fs::exists(results)) {
    dropIncompleteLastLine(results);
    for (const auto& kv : readResults(results, header)) done.insert(kv.first);
  } else {
    writeFileAtomically(results, header);
  }
  return done;
}

// One results row: id, parameter values, metrics, stable, status, exit code, wall time.
std::string resultRow(const SweepSpec& spec, const SweepRunSpec& run, const RunResult& res) {
  std::string row = std::to_string(run.id);
  for (const std::string& v : run.values) row += "," + csvSafe(v);
  for (const std::string& m : spec.metrics) row += "," + sweepNumber(res.metric(m));
  const double band = res.metric("stability.band_force_rms_N");
  const bool stable = res.exit_code != kExitRunFailed && std::isfinite(band) && band <= spec.unstable_band_force_rms_N;
  row += std::string(",") + (stable ? "1" : "0") + "," + statusName(res.exit_code) + "," +
         std::to_string(res.exit_code) + "," + sweepNumber(res.wall_time_s) + "\n";
  return row;
}

RunResult runOne(const Scenario& sc, const RunOptions& ro) {
  RunResult res;
  try {
    res = Run(sc, ro).execute();
  } catch (const std::exception& e) {
    res.exit_code = kExitRunFailed;
    res.failure = e.what();
  }
  return res;
}

}  // namespace

int runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  if (opt.jobs < 1) throw ConfigError("-j must be >= 1");
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw ConfigError("--shard I/N needs 0 <= I < N (got " + std::to_string(opt.shard) + "/" +
                      std::to_string(opt.shards) + ")");
  const std::vector<SweepRunSpec> all = expandSweep(spec);
  const ShardRuns shard = validateShard(spec, all, opt);
  const std::string results = opt.output_dir + "/results.csv";
  const std::set<int> done = openResults(results, sweepHeader(spec), opt);
  std::vector<size_t> todo;
  for (size_t i = 0; i < shard.ids.size(); ++i)
    if (!done.count(shard.ids[i])) todo.push_back(i);

  const std::string& first_model = shard.first_model;
  MjModelPtr compiled = loadMjModel(first_model);
  std::ofstream out(results, std::ios::app | std::ios::binary);
  std::mutex mu;
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0}, failures{0};
  const auto t0 = std::chrono::steady_clock::now();
  auto worker = [&] {
    for (size_t k; (k = next++) < todo.size();) {
      const int id = shard.ids[todo[k]];
      Scenario sc;
      {
        std::lock_guard<std::mutex> lock(mu);  // yaml-cpp trees are not safe to share across threads
        sc = parseRun(spec, shard.base, all[static_cast<size_t>(id)]);
      }
      RunOptions ro;
      ro.compiled = sc.world.model_path == first_model ? compiled.get() : nullptr;
      if (opt.trajectories) {
        ro.output_dir = opt.output_dir + "/runs/" + std::to_string(id);
        prepareOutputDir(ro.output_dir, true);
      }
      const RunResult res = runOne(sc, ro);
      const std::string row = resultRow(spec, all[static_cast<size_t>(id)], res);
      if (res.exit_code == kExitRunFailed) ++failures;
      std::lock_guard<std::mutex> lock(mu);
      out << row << std::flush;  // one whole row per flush: a kill loses at most the runs in flight
      const int n = ++finished;
      if (opt.progress) {
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const double eta = el / n * double(todo.size() - static_cast<size_t>(n));
        std::fprintf(stderr, "\r  runs %d / %zu   elapsed %.0f s   ETA %.0f s ", n, todo.size(), el, eta);
        std::fflush(stderr);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(opt.jobs, static_cast<int>(std::max<size_t>(1, todo.size()))); ++j)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (opt.progress) std::fprintf(stderr, "\n");
  return failures;
}

int mergeSweepResults(const SweepSpec& spec, const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  const std::string header = sweepHeader(spec);
  std::map<int, std::string> rows;
  for (const std::string& d : shard_dirs) {
    const std::string path = d + "/results.csv";
    if (!std::ifstream(path).good()) throw std::runtime_error(path + ": cannot open file");
    for (auto& kv : readResults(path, header)) rows.emplace(kv.first, kv.second);
  }
  std::filesystem::create_directories(out_dir);
  std::string text = header;
  for (const auto& kv : rows) text += kv.second + "\n";
  writeFileAtomically(out_dir + "/results.csv", text);
  return static_cast<int>(expandSweep(spec).size()) - static_cast<int>(rows.size());
}

}  // namespace mocaman
