#include "sim/export/run_export.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <stdexcept>

#include "sim/export/mcap_writer.h"
#include "sim/io/atomic_file.h"
#include "sim/io/csv_field.h"
#include "sim/io/csv_table.h"

namespace mocaman {
namespace {

// One message's JSON, built field by field (numbers as %.9g; non-finite as null).
class Json {
 public:
  Json& num(const char* key, double v) {
    sep(key);
    append(v);
    return *this;
  }
  Json& nums(const char* key, const CsvTable& t, size_t row, const std::vector<int>& cols) {
    sep(key);
    s_ += '[';
    for (size_t i = 0; i < cols.size(); ++i) {
      if (i) s_ += ',';
      append(t.rows[row][static_cast<size_t>(cols[i])]);
    }
    s_ += ']';
    return *this;
  }
  Json& str(const char* key, const std::string& v) {
    sep(key);
    s_ += '"';
    for (char c : v) {
      if (c == '"' || c == '\\') s_ += '\\';
      if (static_cast<unsigned char>(c) >= 0x20) s_ += c;
    }
    s_ += '"';
    return *this;
  }
  std::string done() { return s_ + "}"; }

 private:
  void sep(const char* key) {
    s_ += s_.size() > 1 ? ",\"" : "\"";
    s_ += key;
    s_ += "\":";
  }
  void append(double v) {
    if (!std::isfinite(v)) {
      s_ += "null";
      return;
    }
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    s_ += buf;
  }
  std::string s_ = "{";
};

std::vector<int> columns(const CsvTable& t, const std::string& file, std::initializer_list<const char*> names) {
  std::vector<int> c;
  for (const char* n : names) {
    const int i = t.column(n);
    if (i < 0) throw std::runtime_error(file + ": no column '" + n + "'");
    c.push_back(i);
  }
  return c;
}

// A topic of arrays built from groups of trajectory columns.
struct Topic {
  uint16_t channel;
  std::vector<std::pair<const char*, std::vector<int>>> arrays;
  std::vector<std::pair<const char*, int>> numbers;
};

}  // namespace

void exportRunMcap(const std::string& dir, const std::string& out_path) {
  const std::string traj = dir + "/trajectory.csv", events = dir + "/events.csv";
  const CsvTable t = readCsvTable(traj);
  McapWriter w("", "mocaman export");
  auto topic = [&](const char* name, const char* title, std::vector<std::pair<const char*, std::vector<int>>> arrays,
                   std::vector<std::pair<const char*, int>> numbers) {
    std::string s =
        "{\"title\":\"" + std::string(title) + "\",\"type\":\"object\",\"properties\":{\"t\":{\"type\":\"number\"}";
    for (const auto& a : arrays)
      s += std::string(",\"") + a.first + "\":{\"type\":\"array\",\"items\":{\"type\":\"number\"}}";
    for (const auto& n : numbers) s += std::string(",\"") + n.first + "\":{\"type\":\"number\"}";
    s += "}}";
    return Topic{w.addChannel(w.addSchema(title, s), name), std::move(arrays), std::move(numbers)};
  };
  auto col = [&](const char* n) { return columns(t, traj, {n})[0]; };
  std::vector<Topic> topics;
  topics.push_back(
      topic("/robot/state", "mocaman.RobotState",
            {{"base", columns(t, traj, {"base_x_m", "base_y_m", "base_yaw_rad"})},
             {"q", columns(t, traj, {"q1_rad", "q2_rad", "q3_rad", "q4_rad", "q5_rad", "q6_rad", "q7_rad"})},
             {"tcp_p", columns(t, traj, {"tcp_x_m", "tcp_y_m", "tcp_z_m"})},
             {"tcp_q", columns(t, traj, {"tcp_qw", "tcp_qx", "tcp_qy", "tcp_qz"})},
             {"tcp_v", columns(t, traj, {"tcp_vx_mps", "tcp_vy_mps", "tcp_vz_mps"})}},
            {}));
  topics.push_back(topic("/robot/setpoint", "mocaman.Setpoint",
                         {{"p", columns(t, traj, {"xd_x_m", "xd_y_m", "xd_z_m"})},
                          {"q", columns(t, traj, {"xd_qw", "xd_qx", "xd_qy", "xd_qz"})},
                          {"v", columns(t, traj, {"xd_vx_mps", "xd_vy_mps", "xd_vz_mps"})}},
                         {}));
  topics.push_back(topic("/human/wrench", "mocaman.HumanWrench",
                         {{"force", columns(t, traj, {"human_fx_N", "human_fy_N", "human_fz_N"})},
                          {"moment", columns(t, traj, {"human_mx_Nm", "human_my_Nm", "human_mz_Nm"})}},
                         {}));
  topics.push_back(topic(
      "/sensor/ft", "mocaman.FtReading",
      {{"wrench",
        columns(t, traj,
                {"sensor_fx_N", "sensor_fy_N", "sensor_fz_N", "sensor_mx_Nm", "sensor_my_Nm", "sensor_mz_Nm"})},
       {"estimate", columns(t, traj, {"est_fx_N", "est_fy_N", "est_fz_N", "est_mx_Nm", "est_my_Nm", "est_mz_Nm"})}},
      {}));
  topics.push_back(
      topic("/robot/command", "mocaman.Command",
            {{"tau", columns(t, traj, {"tau1_Nm", "tau2_Nm", "tau3_Nm", "tau4_Nm", "tau5_Nm", "tau6_Nm", "tau7_Nm"})},
             {"base_twist", columns(t, traj, {"base_cmd_vx_mps", "base_cmd_vy_mps", "base_cmd_wz_radps"})}},
            {}));
  topics.push_back(topic("/robot/modes", "mocaman.Modes",
                         {{"buttons", columns(t, traj, {"button1", "button2", "button3", "button4"})}},
                         {{"admittance_on", col("admittance_on")},
                          {"behaviour", col("behaviour")},
                          {"priority", col("priority")},
                          {"gripper_closed", col("gripper_closed")},
                          {"grasped", col("grasped")},
                          {"eta_base", col("eta_base")},
                          {"eta_arm", col("eta_arm")},
                          {"faults", col("faults")}}));
  // The worker: its joint angles, torques, grip force and load proxies when the run has the
  // biomechanical worker, the mannequin's angles always, and the intended hand position.
  std::vector<std::pair<const char*, int>> worker;
  for (size_t i = 0; i < t.columns.size(); ++i) {
    const std::string& c = t.columns[i];
    if (c.rfind("worker_", 0) == 0 || c.rfind("mannequin_", 0) == 0 || c.rfind("hand_target_", 0) == 0)
      worker.emplace_back(c.c_str(), static_cast<int>(i));
  }
  if (!worker.empty()) topics.push_back(topic("/worker/state", "mocaman.WorkerState", {}, worker));
  const uint16_t ev_channel =
      w.addChannel(w.addSchema("mocaman.Event",
                               "{\"title\":\"mocaman.Event\",\"type\":\"object\",\"properties\":{\"t\":{\"type\":"
                               "\"number\"},\"kind\":{\"type\":\"string\"},\"detail\":{\"type\":\"string\"}}}"),
                   "/events");

  const int tcol = col("time_s");
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const double time = t.rows[r][static_cast<size_t>(tcol)];
    const uint64_t ns = static_cast<uint64_t>(std::llround(time * 1e9));
    for (const Topic& tp : topics) {
      Json j;
      j.num("t", time);
      for (const auto& [name, cols] : tp.arrays) j.nums(name, t, r, cols);
      for (const auto& [name, c] : tp.numbers) j.num(name, t.rows[r][static_cast<size_t>(c)]);
      w.addMessage(tp.channel, ns, j.done());
    }
  }
  std::ifstream in(events, std::ios::binary);
  if (!in) throw std::runtime_error(events + ": cannot open file");
  std::vector<std::string> f;
  long line = 0;
  readCsvRecord(in, f, events, line);  // header
  while (readCsvRecord(in, f, events, line)) {
    if (f.size() == 1 && f[0].empty()) continue;
    if (f.size() != 3) throw std::runtime_error(events + ":" + std::to_string(line) + ": expected time_s,kind,detail");
    char* end = nullptr;
    const double time = std::strtod(f[0].c_str(), &end);
    if (f[0].empty() || *end != '\0' || !std::isfinite(time) || time < 0)
      throw std::runtime_error(events + ":" + std::to_string(line) + ": time_s '" + f[0] + "' is not a time");
    w.addMessage(ev_channel, static_cast<uint64_t>(std::llround(time * 1e9)),
                 Json().num("t", time).str("kind", f[1]).str("detail", f[2]).done());
  }
  writeFileAtomically(out_path, w.finish());
}

}  // namespace mocaman
