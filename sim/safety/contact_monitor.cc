#include "sim/safety/contact_monitor.h"

#include <algorithm>

#include "sim/world/mj_handles.h"

namespace mocaman {

namespace {
// Per body: 1 if it is `root` or below it.
std::vector<char> subtree(const mjModel* m, int root) {
  std::vector<char> in(static_cast<size_t>(m->nbody), 0);
  for (int b = 1; b < m->nbody; ++b) {
    int p = b;
    while (p > 0 && p != root) p = m->body_parentid[p];
    in[static_cast<size_t>(b)] = p == root;
  }
  return in;
}
}  // namespace

ContactMonitor::ContactMonitor(const mjModel* m)
    : robot_body_(subtree(m, mjIdOrThrow(m, mjOBJ_BODY, "base_link"))),
      arm_body_(subtree(m, mjIdOrThrow(m, mjOBJ_BODY, "panda_link1"))) {
  qfrc_.assign(static_cast<size_t>(m->nv), 0.0);
  forces_.reserve(64);
  touching_.reserve(64);
  now_.reserve(64);
}

std::string ContactMonitor::geomName(const mjModel* m, int g) const {
  if (const char* n = mj_id2name(m, mjOBJ_GEOM, g)) return n;
  const int b = m->geom_bodyid[g];
  int k = 0;  // index of the geom within its body, for unnamed ones
  for (int i = m->body_geomadr[b]; i < g; ++i) ++k;
  return std::string(mj_id2name(m, mjOBJ_BODY, b)) + "/" + std::to_string(k);
}

void ContactMonitor::update(const mjModel* m, const mjData* d, int tool_body, int holder_body,
                            std::vector<ContactOnset>& onsets) {
  now_.clear();
  forces_.clear();
  std::fill(qfrc_.begin(), qfrc_.end(), 0.0);
  self_collision_ = false;
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    const int b1 = m->geom_bodyid[c.geom1], b2 = m->geom_bodyid[c.geom2];
    const bool r1 = robot_body_[static_cast<size_t>(b1)] != 0, r2 = robot_body_[static_cast<size_t>(b2)] != 0;
    const bool t1 = b1 == tool_body, t2 = b2 == tool_body;
    if (!(r1 || r2 || t1 || t2)) continue;
    mjtNum f6[6];
    mj_contactForce(m, d, i, f6);  // contact frame: normal first; on geom2 from geom1 ... sign below
    const double fn = f6[0];
    if (fn <= 0.0) continue;  // in range but not pushing
    const std::pair<int, int> key(std::min(c.geom1, c.geom2), std::max(c.geom1, c.geom2));
    // (a pair may touch at several points: one onset per pair)
    const bool first_point = std::find(now_.begin(), now_.end(), key) == now_.end();
    if (first_point) now_.push_back(key);
    if (first_point && std::find(touching_.begin(), touching_.end(), key) == touching_.end()) {
      ++count_;
      if (first_time_s_ < 0) first_time_s_ = d->time;
      onsets.push_back({geomName(m, key.first), geomName(m, key.second), fn});
    }
    max_force_N_ = std::max(max_force_N_, fn);
    max_penetration_m_ = std::max(max_penetration_m_, -c.dist);
    if (r1 && r2) {
      self_collision_ = true;
      continue;  // internal: no external wrench
    }
    // The force on geom1's body, world frame: the contact frame's rows are its axes; the
    // reported force acts on geom2 from geom1 along the normal, so geom1 gets its negative.
    Vec3 f_on_2;
    for (int r = 0; r < 3; ++r) f_on_2(r) = c.frame[r] * f6[0] + c.frame[3 + r] * f6[1] + c.frame[6 + r] * f6[2];
    const Vec3 point = Eigen::Map<const Vec3>(c.pos);
    const bool robot_is_1 = r1 || (t1 && !r2);
    const Vec3 f = robot_is_1 ? Vec3(-f_on_2) : f_on_2;
    int body = robot_is_1 ? b1 : b2;
    if (body == tool_body) body = holder_body;            // rigidly welded: the holder feels it at the same point
    if (!arm_body_[static_cast<size_t>(body)]) continue;  // the Panda feels only these
    forces_.emplace_back(point, f);
    mjtNum torque[3] = {0, 0, 0};
    mj_applyFT(m, const_cast<mjData*>(d), f.data(), torque, const_cast<mjtNum*>(point.data()), body, qfrc_.data());
  }
  touching_.swap(now_);
}

Vec6 ContactMonitor::wrenchAbout(const Vec3& p) const {
  Vec6 w = Vec6::Zero();
  for (const auto& [point, f] : forces_) {
    w.head<3>() += f;
    w.tail<3>() += (point - p).cross(f);
  }
  return w;
}

}  // namespace mocaman
