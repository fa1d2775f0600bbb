#include "sim/runner/run_report.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "sim/io/atomic_file.h"
#include "sim/runner/exit_codes.h"

namespace mocaman {
namespace {

std::string jsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

// JSON string body: quotes, backslashes and control characters escaped.
std::string jsonEscape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

double RunResult::metric(const std::string& name) const {
  for (const auto& [k, v] : metrics)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

void checkExpectations(const std::vector<ExpectRule>& expect, RunResult& res) {
  if (res.exit_code != kExitOk) return;
  for (const ExpectRule& r : expect) {
    const double v = res.metric(r.metric);
    char buf[200];
    if (r.has_min && !(v >= r.min)) {
      std::snprintf(buf, sizeof buf, "%s = %.6g < min %.6g", r.metric.c_str(), v, r.min);
      res.failed_expectations.push_back(buf);
    }
    if (r.has_max && !(v <= r.max)) {
      std::snprintf(buf, sizeof buf, "%s = %.6g > max %.6g", r.metric.c_str(), v, r.max);
      res.failed_expectations.push_back(buf);
    }
  }
  if (!res.failed_expectations.empty()) res.exit_code = kExitExpectationFailed;
}

std::string metricsJson(const std::string& name, const RunResult& res) {
  std::ostringstream js;
  js << "{\n  \"scenario\": \"" << jsonEscape(name) << "\",\n  \"status\": \"" << statusName(res.exit_code) << "\",\n";
  js << "  \"failure\": \"" << jsonEscape(res.failure) << "\",\n  \"failed_expectations\": [";
  for (size_t i = 0; i < res.failed_expectations.size(); ++i)
    js << (i ? ", " : "") << "\"" << jsonEscape(res.failed_expectations[i]) << "\"";
  js << "],\n  \"metrics\": {\n";
  for (size_t i = 0; i < res.metrics.size(); ++i)
    js << "    \"" << res.metrics[i].first << "\": " << jsonNumber(res.metrics[i].second)
       << (i + 1 < res.metrics.size() ? ",\n" : "\n");
  js << "  }\n}\n";
  return js.str();
}

void writeRunReport(const std::string& dir, const Scenario& sc, const RunResult& res) {
  writeFileAtomically(dir + "/metrics.json", metricsJson(sc.name, res));
  YAML::Emitter e;
  e << sc.resolved;
  writeFileAtomically(dir + "/scenario.resolved.yaml", std::string(e.c_str()) + "\n");
}

}  // namespace mocaman
