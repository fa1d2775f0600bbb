#include "sim/sweep/sweep_manifest.h"

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace mocaman {
namespace {

// FNV-1a, 64 bits: an identity check, not a defence against forgery.
uint64_t fnv1a(const std::string& s, uint64_t h = 14695981039346656037ull) {
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::string hex(uint64_t h) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::string fileText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The quoted string after `"key": ` on this line, or empty.
std::string quotedValue(const std::string& line, const std::string& key) {
  const std::string k = "\"" + key + "\": \"";
  const size_t a = line.find(k);
  if (a == std::string::npos) return "";
  const size_t b = line.find('"', a + k.size());
  return b == std::string::npos ? "" : line.substr(a + k.size(), b - a - k.size());
}

std::string describe(const SweepSpec& spec, const SweepRunSpec& r) {
  std::string what;
  for (size_t k = 0; k < spec.parameters.size() && k < r.values.size(); ++k)
    what += (k ? ", " : "") + spec.parameters[k].path + "=" + r.values[k];
  if (spec.population > 0) what += std::string(what.empty() ? "" : ", ") + "subject " + std::to_string(r.id);
  return what;
}

}  // namespace

SweepManifest sweepManifest(const SweepSpec& spec, const std::vector<SweepRunSpec>& runs) {
  SweepManifest m;
  m.name = spec.name;
  uint64_t whole = fnv1a(fileText(spec.scenario));
  whole = fnv1a(sweepHeader(spec), whole);
  for (const SweepRunSpec& r : runs) {
    uint64_t h = 14695981039346656037ull;
    for (const std::string& s : r.set) h = fnv1a(s + "\n", h);
    if (!r.scenario.empty()) h = fnv1a("scenario " + hex(fnv1a(fileText(r.scenario))) + "\n", h);
    if (!r.gains.empty()) h = fnv1a("gains " + hex(fnv1a(fileText(r.gains))) + "\n", h);
    m.run_hashes.push_back(hex(h));
    whole = fnv1a(m.run_hashes.back(), whole);
  }
  m.spec_hash = hex(whole);
  return m;
}

std::string manifestJson(const SweepManifest& m) {
  std::string js = "{\n  \"format\": \"mocaman-sweep-1\",\n  \"name\": \"" + m.name + "\",\n  \"spec_hash\": \"" +
                   m.spec_hash + "\",\n  \"runs\": " + std::to_string(m.run_hashes.size()) + ",\n  \"run_hashes\": [";
  for (size_t i = 0; i < m.run_hashes.size(); ++i)
    js += std::string(i ? ",\n    \"" : "\n    \"") + m.run_hashes[i] + "\"";
  return js + "\n  ]\n}\n";
}

SweepManifest readManifest(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open file (not a sweep directory of this version)");
  SweepManifest m;
  bool format = false, in_runs = false;
  for (std::string line; std::getline(in, line);) {
    format = format || quotedValue(line, "format") == "mocaman-sweep-1";
    if (const std::string h = quotedValue(line, "spec_hash"); !h.empty()) m.spec_hash = h;
    if (line.find("\"run_hashes\"") != std::string::npos)
      in_runs = true;
    else if (in_runs && line.find(']') != std::string::npos)
      in_runs = false;
    else if (in_runs) {
      const size_t a = line.find('"'), b = line.rfind('"');
      if (a == std::string::npos || b <= a) throw std::runtime_error(path + ": malformed run_hashes");
      m.run_hashes.push_back(line.substr(a + 1, b - a - 1));
    }
  }
  if (!format || m.spec_hash.empty()) throw std::runtime_error(path + ": not a mocaman sweep manifest");
  return m;
}

void checkSameSweep(const SweepManifest& mine, const SweepManifest& stored, const std::string& path,
                    const SweepSpec& spec, const std::vector<SweepRunSpec>& runs) {
  if (mine.spec_hash == stored.spec_hash) return;
  const size_t n = std::max(mine.run_hashes.size(), stored.run_hashes.size());
  for (size_t i = 0; i < n; ++i) {
    if (i < mine.run_hashes.size() && i < stored.run_hashes.size() && mine.run_hashes[i] == stored.run_hashes[i])
      continue;
    if (i >= mine.run_hashes.size())
      throw ConfigError(path + ": another " + spec.noun + ": it has run " + std::to_string(i) + ", this " + spec.noun +
                        " has " + std::to_string(mine.run_hashes.size()) + " runs");
    throw ConfigError(path + ": another " + spec.noun + ": run " + std::to_string(i) + " (" + describe(spec, runs[i]) +
                      ") " + (i < stored.run_hashes.size() ? "has other settings there" : "is not in it") +
                      " (use another -o, or --force to start over)");
  }
  throw ConfigError(path + ": another " + spec.noun +
                    ": the same runs, but the base scenario or the table's columns differ"
                    " (use another -o, or --force to start over)");
}

}  // namespace mocaman
