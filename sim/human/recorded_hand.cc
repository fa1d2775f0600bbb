#include "sim/human/recorded_hand.h"

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "controller/yaml_reader.h"

namespace mocaman {
namespace {

constexpr const char* kHeader = "tick,force_x_N,force_y_N,force_z_N,moment_x_Nm,moment_y_Nm,moment_z_Nm,buttons,spray";

// One row's fields after the tick; false when malformed.
bool parseInput(std::istringstream& fields, ExternalHandInput& in) {
  std::string f;
  double v[6];
  for (double& x : v) {
    if (!std::getline(fields, f, ',')) return false;
    char* end = nullptr;
    x = std::strtod(f.c_str(), &end);
    if (f.empty() || *end != '\0') return false;
  }
  if (!std::getline(fields, f, ',') || f.size() != 4) return false;
  for (int i = 0; i < 4; ++i) {
    if (f[static_cast<size_t>(i)] != '0' && f[static_cast<size_t>(i)] != '1') return false;
    in.pins[static_cast<size_t>(i)] = f[static_cast<size_t>(i)] == '1';
  }
  if (!std::getline(fields, f, ',') || (f != "0" && f != "1")) return false;
  in.spray_on = f == "1";
  in.force_N = Vec3(v[0], v[1], v[2]);
  in.moment_Nm = Vec3(v[3], v[4], v[5]);
  return !std::getline(fields, f, ',');
}

}  // namespace

bool sameInput(const ExternalHandInput& a, const ExternalHandInput& b) {
  return a.force_N == b.force_N && a.moment_Nm == b.moment_Nm && a.pins == b.pins && a.spray_on == b.spray_on;
}

void InputLogWriter::record(long tick, const ExternalHandInput& in) {
  if (sameInput(in, rows_.empty() ? ExternalHandInput{} : rows_.back().in)) return;  // holds until changed
  rows_.push_back({tick, in});
}

std::string InputLogWriter::text(long end_tick) const {
  std::string out = std::string(kHeader) + "\n";
  char buf[256];
  for (const InputLogRow& r : rows_) {
    const ExternalHandInput& in = r.in;
    std::snprintf(buf, sizeof buf, "%ld,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%d%d%d%d,%d\n", r.tick, in.force_N.x(),
                  in.force_N.y(), in.force_N.z(), in.moment_Nm.x(), in.moment_Nm.y(), in.moment_Nm.z(), in.pins[0],
                  in.pins[1], in.pins[2], in.pins[3], in.spray_on);
    out += buf;
  }
  return out + std::to_string(end_tick) + ",end\n";
}

RecordedHand::RecordedHand(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path + ": cannot open the input log");
  std::string line;
  int n = 1;
  if (!std::getline(file, line) || line != kHeader) throw ConfigError(path + ":1: expected the header " + kHeader);
  end_tick_ = -1;
  while (std::getline(file, line)) {
    ++n;
    const std::string where = path + ":" + std::to_string(n) + ": ";
    if (end_tick_ >= 0) throw ConfigError(where + "rows after the 'end' row");
    std::istringstream fields(line);
    std::string f;
    std::getline(fields, f, ',');
    char* end = nullptr;
    const long tick = std::strtol(f.c_str(), &end, 10);
    if (f.empty() || *end != '\0' || tick < 0) throw ConfigError(where + "expected a tick index >= 0");
    if (!rows_.empty() && tick <= rows_.back().tick) throw ConfigError(where + "ticks must increase");
    if (line == f + ",end") {
      end_tick_ = tick;
      continue;
    }
    InputLogRow row{tick, {}};
    if (!parseInput(fields, row.in))
      throw ConfigError(where +
                        "expected tick, six numbers (force N, moment Nm), four 0/1 button digits and 0/1 spray");
    rows_.push_back(row);
  }
  if (end_tick_ < 0) throw ConfigError(path + ": no 'tick,end' row (the session's length)");
  if (!rows_.empty() && rows_.back().tick >= end_tick_) throw ConfigError(path + ": the 'end' row must come last");
}

ExternalHandInput RecordedHand::input(long tick) {
  while (next_ < rows_.size() && rows_[next_].tick <= tick) current_ = rows_[next_++].in;
  return current_;
}

}  // namespace mocaman
