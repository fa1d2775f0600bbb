#include "sim/sweep/sweep.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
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

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

std::vector<double> spaced(YamlMap& m, const std::string& key, bool log) {
  const YAML::Node n = m.raw(key);
  if (!n.IsSequence() || n.size() != 3) m.fail(key, "expected [first, last, count]");
  const double a = n[0].as<double>(), b = n[1].as<double>();
  const int count = n[2].as<int>();
  if (count < 1) m.fail(key, "empty range (count < 1)");
  if (log && (a <= 0 || b <= 0)) m.fail(key, "logspace needs positive ends");
  std::vector<double> v;
  for (int i = 0; i < count; ++i) {
    const double u = count == 1 ? 0.0 : double(i) / double(count - 1);
    v.push_back(log ? a * std::pow(b / a, u) : a + (b - a) * u);
  }
  return v;
}

std::string csvSafe(const std::string& s) {
  return s.find_first_of(",\"\n") == std::string::npos ? s : "\"" + s + "\"";
}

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

SweepSpec loadSweep(const std::string& path) {
  YamlMap m(loadYamlFile(path), path);
  SweepSpec s;
  s.file = path;
  s.name = m.get<std::string>("name");
  const std::string scenario = m.get<std::string>("scenario");
  s.scenario =
      std::filesystem::absolute(std::filesystem::path(directoryOf(path)) / scenario).lexically_normal().string();
  if (!std::ifstream(s.scenario).good()) m.fail("scenario", "cannot open '" + s.scenario + "'");
  const YAML::Node fixed = m.raw("set");
  if (fixed.IsDefined() && !fixed.IsNull()) {
    if (!fixed.IsMap()) m.fail("set", "expected a map of path: value");
    for (const auto& kv : fixed) {
      YAML::Emitter e;
      e << YAML::Flow << kv.second;
      s.fixed_set.push_back(kv.first.as<std::string>() + "=" + e.c_str());
    }
  }
  YamlMap random = m.map("random");
  s.random_samples = random.get<int>("samples", 0);
  if (s.random_samples < 0) random.fail("samples", "must be >= 0");
  s.random_seed = static_cast<uint64_t>(random.get<long long>("seed", 1));
  random.finish();
  const YAML::Node params = m.raw("parameters");
  if (!params.IsSequence() || params.size() == 0) m.fail("parameters", "expected a non-empty list");
  for (size_t i = 0; i < params.size(); ++i) {
    YamlMap p(params[i], path, "parameters." + std::to_string(i));
    SweepParameter sp;
    sp.path = p.get<std::string>("path");
    int kinds = 0;
    if (p.has("values")) {
      ++kinds;
      const YAML::Node v = p.raw("values");
      if (!v.IsSequence() || v.size() == 0) p.fail("values", "empty range");
      for (const auto& x : v) {
        if (!x.IsScalar()) p.fail("values", "values must be single numbers, booleans or names");
        sp.values.push_back(x.Scalar());
      }
    } else {
      p.allow("values");
    }
    for (const char* k : {"linspace", "logspace"}) {
      if (!p.has(k)) {
        p.allow(k);
        continue;
      }
      ++kinds;
      for (double v : spaced(p, k, std::string(k) == "logspace")) sp.values.push_back(number(v));
    }
    if (p.has("range")) {
      ++kinds;
      const YAML::Node r = p.raw("range");
      if (!r.IsSequence() || r.size() != 2) p.fail("range", "expected [low, high]");
      sp.lo = r[0].as<double>();
      sp.hi = r[1].as<double>();
      if (!(sp.hi > sp.lo)) p.fail("range", "empty range (high <= low)");
      sp.has_range = true;
      sp.log = p.get<bool>("log", false);
      if (sp.log && sp.lo <= 0) p.fail("range", "log sampling needs a positive range");
    } else {
      p.allow("range");
      p.allow("log");
    }
    if (kinds != 1) p.fail("path", "give exactly one of values, linspace, logspace or range");
    if (s.random_samples > 0 && !sp.has_range) p.fail("range", "random sampling needs a range for every parameter");
    if (s.random_samples == 0 && sp.has_range) p.fail("range", "a range needs random: {samples: N}");
    p.finish();
    s.parameters.push_back(sp);
  }
  const YAML::Node metrics = m.raw("metrics");
  if (!metrics.IsSequence() || metrics.size() == 0) m.fail("metrics", "expected a list of metric names");
  for (const auto& x : metrics) s.metrics.push_back(x.as<std::string>());
  s.unstable_late_force_std_N = m.positive("unstable_late_force_std_N", 2.0);
  m.finish();
  return s;
}

std::vector<SweepRunSpec> expandSweep(const SweepSpec& s) {
  std::vector<std::vector<std::string>> combos;
  if (s.random_samples > 0) {
    std::mt19937_64 rng(s.random_seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < s.random_samples; ++k) {
      std::vector<std::string> c;
      for (const SweepParameter& p : s.parameters) {
        const double x = u(rng);
        c.push_back(number(p.log ? p.lo * std::pow(p.hi / p.lo, x) : p.lo + (p.hi - p.lo) * x));
      }
      combos.push_back(c);
    }
  } else {
    combos.push_back({});
    for (const SweepParameter& p : s.parameters) {
      std::vector<std::vector<std::string>> next;
      for (const auto& c : combos)
        for (const auto& v : p.values) {
          auto e = c;
          e.push_back(v);
          next.push_back(e);
        }
      combos = next;
    }
  }
  std::vector<SweepRunSpec> runs;
  for (size_t i = 0; i < combos.size(); ++i) {
    SweepRunSpec r;
    r.id = static_cast<int>(i);
    r.values = combos[i];
    r.set = s.fixed_set;
    for (size_t k = 0; k < s.parameters.size(); ++k) r.set.push_back(s.parameters[k].path + "=" + combos[i][k]);
    runs.push_back(r);
  }
  return runs;
}

std::string sweepHeader(const SweepSpec& s) {
  std::string h = "run_id";
  for (const auto& p : s.parameters) h += "," + csvSafe("param:" + p.path);
  for (const auto& m : s.metrics) h += "," + csvSafe(m);
  return h + ",stable,status,exit_code,wall_time_s\n";
}

int runSweep(const SweepSpec& spec, const SweepOptions& opt) {
  if (opt.jobs < 1) throw ConfigError("-j must be >= 1");
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw ConfigError("--shard I/N needs 0 <= I < N (got " + std::to_string(opt.shard) + "/" +
                      std::to_string(opt.shards) + ")");
  const std::vector<SweepRunSpec> all = expandSweep(spec);
  const YAML::Node base = loadYamlFile(spec.scenario);

  // Validate every run of this shard before anything runs or is written.
  std::vector<Scenario> scenarios;
  std::vector<int> ids;
  for (const SweepRunSpec& r : all) {
    if (r.id % opt.shards != opt.shard) continue;
    try {
      ScenarioOverrides ov;
      ov.set = r.set;
      scenarios.push_back(parseScenario(YAML::Clone(base), spec.scenario, ov));
      ids.push_back(r.id);
    } catch (const std::exception& e) {
      std::string what;
      for (size_t k = 0; k < spec.parameters.size(); ++k)
        what += (k ? ", " : "") + spec.parameters[k].path + "=" + r.values[k];
      throw ConfigError(spec.file + ": run " + std::to_string(r.id) + " (" + what + "): " + e.what());
    }
  }
  {
    // Model-dependent names (paths, sites, metrics) once, on the first run.
    if (scenarios.empty()) throw ConfigError(spec.file + ": this shard has no runs");
    Scenario probe = scenarios.front();
    const MjModelPtr model = checkScenario(probe);
    const World world(probe.world, model.get());
    const std::vector<std::string> known = RunMetrics::names(probe, world, *makeTask(probe.task, world));
    for (const std::string& m : spec.metrics)
      if (std::find(known.begin(), known.end(), m) == known.end())
        throw ConfigError(spec.file + ": field 'metrics': unknown metric '" + m + "'");
  }

  namespace fs = std::filesystem;
  const std::string results = opt.output_dir + "/results.csv";
  const std::string header = sweepHeader(spec);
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
  std::vector<size_t> todo;
  for (size_t i = 0; i < ids.size(); ++i)
    if (!done.count(ids[i])) todo.push_back(i);

  MjModelPtr compiled = loadMjModel(scenarios.front().world.model_path);
  std::ofstream out(results, std::ios::app | std::ios::binary);
  std::mutex mu;
  std::atomic<size_t> next{0};
  std::atomic<int> finished{0}, failures{0};
  const auto t0 = std::chrono::steady_clock::now();

  auto worker = [&] {
    for (size_t k; (k = next++) < todo.size();) {
      const size_t i = todo[k];
      const Scenario& sc = scenarios[i];
      const int id = ids[i];
      RunOptions ro;
      ro.compiled = sc.world.model_path == scenarios.front().world.model_path ? compiled.get() : nullptr;
      if (opt.trajectories) {
        ro.output_dir = opt.output_dir + "/runs/" + std::to_string(id);
        prepareOutputDir(ro.output_dir, true);
      }
      RunResult res;
      try {
        Run run(sc, ro);
        res = run.execute();
      } catch (const std::exception& e) {
        res.exit_code = kExitRunFailed;
        res.failure = e.what();
      }
      std::string row = std::to_string(id);
      for (const std::string& v : all[static_cast<size_t>(id)].values) row += "," + csvSafe(v);
      for (const std::string& m : spec.metrics) row += "," + number(res.metric(m));
      const double late = res.metric("stability.late_force_std_N");
      const bool stable =
          res.exit_code != kExitRunFailed && std::isfinite(late) && late <= spec.unstable_late_force_std_N;
      row += std::string(",") + (stable ? "1" : "0") + "," + statusName(res.exit_code) + "," +
             std::to_string(res.exit_code) + "," + number(res.wall_time_s) + "\n";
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
