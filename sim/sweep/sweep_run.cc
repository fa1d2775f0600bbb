#include "sim/sweep/sweep.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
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
#include "sim/io/csv_field.h"
#include "sim/io/interrupt.h"
#include "sim/io/io_error.h"
#include "sim/io/output_commit.h"
#include "sim/runner/exit_codes.h"
#include "sim/runner/run.h"
#include "sim/runner/validate.h"
#include "sim/sweep/sweep_manifest.h"
#include "sim/tasks/task_factory.h"
#include "sim/world/mj_handles.h"

namespace mocaman {
namespace {

// Existing result rows by run id (each record as written, RFC 4180: a quoted field may hold
// commas, quotes and line ends).
std::map<int, std::string> readResults(const std::string& path, const std::string& header) {
  std::map<int, std::string> rows;
  std::ifstream in(path, std::ios::binary);
  if (!in) return rows;
  std::string first;
  std::getline(in, first);
  if (first + "\n" != header) throw ConfigError(path + ": its columns differ from this sweep's");
  long line = 1;
  std::vector<std::string> fields;
  for (std::string raw; readCsvRecord(in, fields, path, line, &raw);) {
    if (raw.empty()) continue;
    size_t used = 0;
    int id = -1;
    try {
      id = std::stoi(fields[0], &used);
    } catch (const std::exception&) {
    }
    if (id < 0 || used != fields[0].size()) throw ConfigError(path + ":" + std::to_string(line) + ": bad run_id");
    rows[id] = raw;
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
  try {  // the controller's URDF and the worker: an error common to every run stops the sweep here
    RunOptions ro;
    ro.compiled = model.get();
    const Run check(*probe, ro);
  } catch (const std::exception& e) {
    throw ConfigError(spec.file + ": run " + std::to_string(shard.ids.front()) + ": " + e.what());
  }
  const World world(probe->world, model.get());
  const std::vector<std::string> known = RunMetrics::names(*probe, world, *makeTask(probe->task, world));
  for (const std::string& m : spec.metrics)
    if (std::find(known.begin(), known.end(), m) == known.end())
      throw ConfigError(spec.file + ": field 'metrics': unknown metric '" + m + "'");
  return shard;
}

// Where a sweep writes: a new or replaced sweep into the output protocol's staging directory
// (sim/io/output_commit.h), committed when it ends; --resume appends to the existing results.csv
// in place, under the directory's lock, after checking sweep.json is this sweep's.
struct SweepOutput {
  std::unique_ptr<OutputCommit> commit;
  std::unique_ptr<OutputLock> lock;
  std::string dir;
  std::set<int> done;
};

SweepOutput openSweepOutput(const SweepSpec& spec, const std::vector<SweepRunSpec>& all, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  const std::string results = opt.output_dir + "/results.csv", header = sweepHeader(spec);
  const SweepManifest mine = sweepManifest(spec, all);
  SweepOutput o;
  if (opt.resume && fs::exists(results)) {
    o.lock = std::make_unique<OutputLock>(opt.output_dir);
    checkSameSweep(mine, readManifest(opt.output_dir + "/sweep.json"), opt.output_dir + "/sweep.json", spec, all);
    dropIncompleteLastLine(results);
    for (const auto& kv : readResults(results, header)) o.done.insert(kv.first);
    o.dir = opt.output_dir;
    return o;
  }
  if (fs::exists(results) && !opt.force)
    throw ConfigError(results + ": exists (use --resume to continue it, --force to start over)");
  o.commit = std::make_unique<OutputCommit>(opt.output_dir, OutputKind::kDirectory, opt.force);
  writeFileAtomically(o.commit->staging() + "/sweep.json", manifestJson(mine));
  writeFileAtomically(o.commit->staging() + "/results.csv", header);
  // A new sweep is in place at once (the lock stays held) and appends there: even a SIGKILL
  // loses no finished row. One replacing earlier results stays staged until it is complete.
  if (!o.commit->replacesEarlier()) o.commit->commit();
  o.dir = o.commit->committed() ? opt.output_dir : o.commit->staging();
  return o;
}

// The end of a sweep: a staged one (it replaces earlier results) is committed when complete and
// discarded when interrupted; one in place keeps its rows for --resume.
void closeSweepOutput(SweepOutput& o, const SweepOptions& opt, size_t done, size_t total) {
  const bool staged = o.commit && !o.commit->committed();
  if (stopSignal() == 0) {
    if (staged) o.commit->commit();
    return;
  }
  if (staged) {
    o.commit->discard();
    std::fprintf(stderr, "mocaman sweep: interrupted: earlier results in %s kept, this sweep discarded\n",
                 opt.output_dir.c_str());
    return;
  }
  std::fprintf(stderr, "mocaman sweep: interrupted: %zu of %zu runs in %s/results.csv (continue with --resume)\n", done,
               total, opt.output_dir.c_str());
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

// A run's error is its row (status failed), except a failure of the system (disk full), which
// stops the sweep.
RunResult runOne(const Scenario& sc, const RunOptions& ro) {
  RunResult res;
  try {
    res = Run(sc, ro).execute();
  } catch (const IoError&) {
    throw;
  } catch (const std::exception& e) {
    res.exit_code = kExitRunFailed;
    res.failure = e.what();
  }
  return res;
}

// With --trajectories each run's files go to runs/<id>/, through the output protocol: an
// interrupted run leaves nothing there, a resumed one replaces it.
RunResult runWithFiles(const Scenario& sc, RunOptions ro, const std::string& dir) {
  std::filesystem::create_directories(std::filesystem::path(dir).parent_path());
  OutputCommit out(dir, OutputKind::kDirectory, true);
  ro.output_dir = out.staging();
  const RunResult res = runOne(sc, ro);
  if (res.exit_code <= kExitSignalBase) out.commit();
  return res;
}

// Appends one whole row and flushes it: a kill loses at most the runs in flight; a failed write
// (disk full) is an IoError, never a silently lost row.
void appendRow(std::ofstream& out, const std::string& row, const std::string& path) {
  errno = 0;
  out << row << std::flush;
  if (!out) throwIoError(path, errno);
}

}  // namespace

int runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  if (opt.jobs < 1) throw ConfigError("-j must be >= 1");
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw ConfigError("--shard I/N needs 0 <= I < N (got " + std::to_string(opt.shard) + "/" +
                      std::to_string(opt.shards) + ")");
  const std::vector<SweepRunSpec> all = expandSweep(spec);
  const ShardRuns shard = validateShard(spec, all, opt);
  SweepOutput output = openSweepOutput(spec, all, opt);
  const std::string results = output.dir + "/results.csv";
  std::vector<size_t> todo;
  for (size_t i = 0; i < shard.ids.size(); ++i)
    if (!output.done.count(shard.ids[i])) todo.push_back(i);

  const std::string& first_model = shard.first_model;
  MjModelPtr compiled = loadMjModel(first_model);
  std::ofstream out(results, std::ios::app | std::ios::binary);
  std::mutex mu;
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0}, failures{0};
  std::atomic<bool> stop{false};
  std::exception_ptr error;
  const auto t0 = std::chrono::steady_clock::now();
  auto work = [&](size_t k) {
    const int id = shard.ids[todo[k]];
    Scenario sc;
    {
      std::lock_guard<std::mutex> lock(mu);  // yaml-cpp trees are not safe to share across threads
      sc = parseRun(spec, shard.base, all[static_cast<size_t>(id)]);
    }
    RunOptions ro;
    ro.compiled = sc.world.model_path == first_model ? compiled.get() : nullptr;
    const RunResult res =
        opt.trajectories ? runWithFiles(sc, ro, output.dir + "/runs/" + std::to_string(id)) : runOne(sc, ro);
    if (res.exit_code > kExitSignalBase) return;  // interrupted: no row, --resume runs it again
    const std::string row = resultRow(spec, all[static_cast<size_t>(id)], res);
    if (res.exit_code == kExitRunFailed) ++failures;
    std::lock_guard<std::mutex> lock(mu);
    appendRow(out, row, results);
    const int n = ++finished;
    if (opt.progress) {
      const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double eta = el / n * double(todo.size() - static_cast<size_t>(n));
      std::fprintf(stderr, "\r  runs %d / %zu   elapsed %.0f s   ETA %.0f s ", n, todo.size(), el, eta);
      std::fflush(stderr);
    }
  };
  auto worker = [&] {
    for (size_t k; !stop && stopSignal() == 0 && (k = next++) < todo.size();) {
      try {
        work(k);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        if (!error) error = std::current_exception();
        stop = true;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int j = 0; j < std::min<int>(opt.jobs, static_cast<int>(std::max<size_t>(1, todo.size()))); ++j)
    pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  if (opt.progress) std::fprintf(stderr, "\n");
  out.close();
  if (error) std::rethrow_exception(error);
  closeSweepOutput(output, opt, output.done.size() + static_cast<size_t>(finished.load()), shard.ids.size());
  return failures;
}

int mergeSweepResults(const SweepSpec& spec, const std::vector<std::string>& shard_dirs, const std::string& out_dir,
                      bool force) {
  const std::string header = sweepHeader(spec);
  const std::vector<SweepRunSpec> all = expandSweep(spec);
  const SweepManifest mine = sweepManifest(spec, all);
  std::map<int, std::string> rows;
  for (const std::string& d : shard_dirs) {
    const std::string path = d + "/results.csv";
    if (!std::ifstream(path).good()) throw ConfigError(path + ": cannot open file");
    checkSameSweep(mine, readManifest(d + "/sweep.json"), d + "/sweep.json", spec, all);
    for (auto& kv : readResults(path, header)) rows.emplace(kv.first, kv.second);
  }
  std::filesystem::create_directories(out_dir);
  OutputCommit results(out_dir + "/results.csv", OutputKind::kFile, force);  // refuses an existing one without --force
  std::string text = header;
  for (const auto& kv : rows) text += kv.second + "\n";
  writeFileAtomically(out_dir + "/sweep.json", manifestJson(mine));
  writeFileAtomically(results.staging(), text);
  results.commit();
  return static_cast<int>(all.size()) - static_cast<int>(rows.size());
}

}  // namespace mocaman
