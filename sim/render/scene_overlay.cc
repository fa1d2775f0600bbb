#include "sim/render/scene_overlay.h"

#include <algorithm>
#include <array>
#include <cstdio>
#include <string>

#include "sim/render/overlay_layout.h"

namespace mocaman {
namespace {

constexpr double kForceArrowScale_m_per_N = 0.01;

void addGeom(mjvScene& scn, int type, const mjtNum size[3], const mjtNum pos[3], const mjtNum mat[9],
             const float rgba[4]) {
  if (scn.ngeom >= scn.maxgeom) return;
  mjvGeom* g = scn.geoms + scn.ngeom++;
  mjv_initGeom(g, type, size, pos, mat, rgba);
  g->category = mjCAT_DECOR;
}

void addConnector(mjvScene& scn, int type, double width, const Vec3& a, const Vec3& b, const float rgba[4]) {
  if (scn.ngeom >= scn.maxgeom || (b - a).norm() < 1e-6) return;
  mjvGeom* g = scn.geoms + scn.ngeom++;
  mjv_initGeom(g, type, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, type, width, a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  g->category = mjCAT_DECOR;
}

void addMannequin(mjvScene& scn, const MannequinPose& b) {
  const float skin[4] = {0.85f, 0.68f, 0.55f, 1.0f}, shirt[4] = {0.2f, 0.35f, 0.6f, 1.0f},
              trousers[4] = {0.2f, 0.2f, 0.25f, 1.0f};
  addConnector(scn, mjGEOM_CAPSULE, 0.13, b.pelvis + Vec3(0, 0, 0.08), b.neck - Vec3(0, 0, 0.1), shirt);
  addConnector(scn, mjGEOM_CAPSULE, 0.05, b.shoulder_l, b.shoulder_r, shirt);
  const mjtNum head[3] = {0.1, 0.1, 0.1};
  addGeom(scn, mjGEOM_SPHERE, head, b.head.data(), nullptr, skin);
  addConnector(scn, mjGEOM_CAPSULE, 0.045, b.shoulder_r, b.elbow_r, shirt);
  addConnector(scn, mjGEOM_CAPSULE, 0.038, b.elbow_r, b.hand_r, skin);
  addConnector(scn, mjGEOM_CAPSULE, 0.045, b.shoulder_l, b.elbow_l, shirt);
  addConnector(scn, mjGEOM_CAPSULE, 0.038, b.elbow_l, b.hand_l, skin);
  addConnector(scn, mjGEOM_CAPSULE, 0.07, b.hip_r, b.knee_r, trousers);
  addConnector(scn, mjGEOM_CAPSULE, 0.055, b.knee_r, b.foot_r, trousers);
  addConnector(scn, mjGEOM_CAPSULE, 0.07, b.hip_l, b.knee_l, trousers);
  addConnector(scn, mjGEOM_CAPSULE, 0.055, b.knee_l, b.foot_l, trousers);
}

// The button board: four squares, lit while pressed, each with its number.
void drawButtonBoard(const StepSnapshot& st, const mjrRect& view, const OverlayLayout& l, mjrContext* c) {
  const float lit[4][3] = {{0.95f, 0.15f, 0.15f}, {0.15f, 0.85f, 0.15f}, {0.2f, 0.45f, 1.0f}, {1.0f, 0.85f, 0.1f}};
  const int s = l.button_px, gap = l.button_gap_px;
  for (int i = 0; i < 4; ++i) {
    const mjrRect r{view.left + gap + i * (s + gap), view.bottom + gap, s, s};
    const float k = st.pins[static_cast<size_t>(i)] ? 1.0f : 0.25f;
    mjr_rectangle(r, lit[i][0] * k, lit[i][1] * k, lit[i][2] * k, 1.0f);
    // mjr_rectangle leaves the viewport on the square: mjr_text's coordinates are relative to it.
    const char label[2] = {static_cast<char>('1' + i), 0};
    mjr_text(mjFONT_NORMAL, label, c, 0.3f, 0.25f, 1, 1, 1);
  }
}

}  // namespace

mjvOption sceneVisualOptions() {
  mjvOption vopt;
  mjv_defaultOption(&vopt);
  vopt.geomgroup[3] = 1;  // the wall (group 3, the painter's ray group)
  vopt.geomgroup[4] = 0;  // frames and sites of group 4 stay hidden
  return vopt;
}

void addForceArrow(mjvScene& scn, const Vec3& at, const Vec3& f_N, const float rgba[4]) {
  if (f_N.norm() > 0.5) addConnector(scn, mjGEOM_ARROW, 0.012, at, at + kForceArrowScale_m_per_N * f_N, rgba);
}

void SceneDecorations::add(mjvScene& scn, const StepSnapshot& snap) {
  // Surface marks (paint): thinned to about one per half spot radius along the tool's track.
  static const std::vector<SurfaceSpot> kNone;
  const std::vector<SurfaceSpot>& deposits = snap.spots ? *snap.spots : kNone;
  for (; paint_seen_ < deposits.size(); ++paint_seen_) {
    const SurfaceSpot& d = deposits[paint_seen_];
    bool near = false;
    for (size_t k = paint_kept_.size(); k-- > 0 && paint_kept_.size() - k <= 40;)
      near |= (deposits[static_cast<size_t>(paint_kept_[k])].p - d.p).norm() < 0.5 * d.radius_m;
    if (!near) paint_kept_.push_back(static_cast<int>(paint_seen_));
  }
  const Vec3 n = snap.spot_normal;
  const Eigen::Matrix3d R = Eigen::Quaterniond::FromTwoVectors(Vec3::UnitZ(), n).toRotationMatrix();
  mjtNum mat[9];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) mat[3 * r + c] = R(r, c);
  const float paint_rgba[2][4] = {{0.95f, 0.45f, 0.05f, 0.85f}, {0.1f, 0.65f, 0.2f, 0.85f}};
  const float over_rgba[4] = {0.5f, 0.5f, 0.5f, 0.6f};
  for (int k : paint_kept_) {
    const SurfaceSpot& d = deposits[static_cast<size_t>(k)];
    const mjtNum size[3] = {d.radius_m, d.radius_m, 0.0008};
    const Vec3 p = d.p + 0.0015 * n;
    addGeom(scn, mjGEOM_CYLINDER, size, p.data(), mat, d.group < 0 ? over_rgba : paint_rgba[d.group % 2]);
  }
  if (snap.body) addMannequin(scn, *snap.body);
  // The human force on the handle, scaled by magnitude.
  const float arrow[4] = {0.95f, 0.1f, 0.1f, 0.9f};
  addForceArrow(scn, snap.grip_p, snap.human_force_N, arrow);
}

int overlayFontScale(int view_width, int view_height) {
  // The overlay's text is sized for one view: MuJoCo's fonts come in fixed scales, and 2.2.2
  // raises any scale under 100 to 100 (18 px lines), so small views show less instead
  // (overlay_layout.h).
  return std::min(view_width, view_height) < 800 ? mjFONTSCALE_100 : mjFONTSCALE_150;
}

void drawRunOverlay(const StepSnapshot& st, const mjrRect& view, const mjrContext& con) {
  mjrContext* c = const_cast<mjrContext*>(&con);  // MuJoCo's overlay calls take a mutable context, read only
  // The layout depends on the view's size and the font only: decided once per size, not per frame.
  struct LayoutCache {
    int w = -1, h = -1, char_h = -1;
    OverlayLayout layout;
  };
  thread_local LayoutCache cache;
  if (cache.w != view.width || cache.h != view.height || cache.char_h != con.charHeight) {
    cache = {view.width, view.height, con.charHeight,
             layoutRunOverlay(view.width, view.height, FontMetrics{con.charWidth, con.charHeight})};
  }
  const OverlayLayout& l = cache.layout;
  const char* behaviour[3] = {"low", "medium", "high"};
  char time[32], force[32];
  std::snprintf(time, sizeof time, "%.2f s", st.time_s);
  std::snprintf(force, sizeof force, "%.1f N", st.human_force_N.norm());
  const std::array<std::string, kOverlayLines> values = {
      time,
      st.admittance_on ? "admittance ON" : "admittance off",
      behaviour[std::clamp(st.behaviour, 0, 2)],
      st.priority == Priority::kLocomotion ? "locomotion" : "manipulation",
      st.gripper_closed ? (st.holding_tool ? "gripper closed (holding)" : "gripper closed") : "gripper open",
      force};
  std::string labels, table;
  overlayTableText(l, values, labels, table);
  if (!table.empty())
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, view, l.labels ? labels.c_str() : table.c_str(),
                l.labels ? table.c_str() : nullptr, c);
  if (l.buttons) drawButtonBoard(st, view, l, c);
  if (l.spray && st.tool_on) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, view, "SPRAY", nullptr, c);
}

}  // namespace mocaman
