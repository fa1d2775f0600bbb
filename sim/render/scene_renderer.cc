#include "sim/render/scene_renderer.h"

#include "sim/render/frame_checks.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mocaman {
namespace {

constexpr int kMaxGeoms = 8000;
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

}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, const RenderOptions& opt) : opt_(opt) {
  if (opt.cameras.empty() || opt.cameras.size() > 2)
    throw std::runtime_error("give one camera, or two for side by side");
  checkFrameSize(opt.width, opt.height);
  if (opt.width > m->vis.global.offwidth || opt.height > m->vis.global.offheight)
    throw std::runtime_error("--size " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
                             " exceeds the model's offscreen buffer " + std::to_string(m->vis.global.offwidth) + "x" +
                             std::to_string(m->vis.global.offheight) + " (<visual><global offwidth offheight>)");
  for (const std::string& name : opt.cameras) {
    mjvCamera cam;
    mjv_defaultCamera(&cam);
    if (name == "track") {
      cam.type = mjCAMERA_TRACKING;
      cam.trackbodyid = mj_name2id(m, mjOBJ_BODY, "base_link");
      cam.distance = 4.2;
      cam.elevation = -22;
      cam.azimuth = 125;
    } else {
      const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
      if (id < 0) {
        std::string known = "track";
        for (int c = 0; c < m->ncam; ++c) known += std::string(", ") + mj_id2name(m, mjOBJ_CAMERA, c);
        throw std::runtime_error("unknown camera '" + name + "' (" + known + ")");
      }
      cam.type = mjCAMERA_FIXED;
      cam.fixedcamid = id;
    }
    cams_.push_back(cam);
  }
  mjv_defaultOption(&vopt_);
  vopt_.geomgroup[3] = 1;  // the wall (group 3, the painter's ray group)
  vopt_.geomgroup[4] = 0;  // frames and sites of group 4 stay hidden
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, kMaxGeoms);
  mjr_defaultContext(&con_);
  // The overlay's text is sized for one view: MuJoCo's fonts come in fixed scales.
  const int view = std::min(opt.width / static_cast<int>(opt.cameras.size()), opt.height);
  mjr_makeContext(m, &con_, view < 400 ? mjFONTSCALE_50 : view < 800 ? mjFONTSCALE_100 : mjFONTSCALE_150);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo could not use its offscreen buffer");
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void SceneRenderer::addDecorations(const StepSnapshot& snap) {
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
    addGeom(scn_, mjGEOM_CYLINDER, size, p.data(), mat, d.group < 0 ? over_rgba : paint_rgba[d.group % 2]);
  }
  // The mannequin.
  if (!snap.body) return;
  const MannequinPose& b = *snap.body;
  const float skin[4] = {0.85f, 0.68f, 0.55f, 1.0f}, shirt[4] = {0.2f, 0.35f, 0.6f, 1.0f},
              trousers[4] = {0.2f, 0.2f, 0.25f, 1.0f};
  addConnector(scn_, mjGEOM_CAPSULE, 0.13, b.pelvis + Vec3(0, 0, 0.08), b.neck - Vec3(0, 0, 0.1), shirt);
  addConnector(scn_, mjGEOM_CAPSULE, 0.05, b.shoulder_l, b.shoulder_r, shirt);
  const mjtNum head[3] = {0.1, 0.1, 0.1};
  addGeom(scn_, mjGEOM_SPHERE, head, b.head.data(), nullptr, skin);
  addConnector(scn_, mjGEOM_CAPSULE, 0.045, b.shoulder_r, b.elbow_r, shirt);
  addConnector(scn_, mjGEOM_CAPSULE, 0.038, b.elbow_r, b.hand_r, skin);
  addConnector(scn_, mjGEOM_CAPSULE, 0.045, b.shoulder_l, b.elbow_l, shirt);
  addConnector(scn_, mjGEOM_CAPSULE, 0.038, b.elbow_l, b.hand_l, skin);
  addConnector(scn_, mjGEOM_CAPSULE, 0.07, b.hip_r, b.knee_r, trousers);
  addConnector(scn_, mjGEOM_CAPSULE, 0.055, b.knee_r, b.foot_r, trousers);
  addConnector(scn_, mjGEOM_CAPSULE, 0.07, b.hip_l, b.knee_l, trousers);
  addConnector(scn_, mjGEOM_CAPSULE, 0.055, b.knee_l, b.foot_l, trousers);
  // The human force on the handle, scaled by magnitude.
  const Vec3& f = snap.human_force_N;
  const float arrow[4] = {0.95f, 0.1f, 0.1f, 0.9f};
  if (f.norm() > 0.5)
    addConnector(scn_, mjGEOM_ARROW, 0.012, snap.grip_p, snap.grip_p + kForceArrowScale_m_per_N * f, arrow);
}

// Drawn inside `view` (the first camera's viewport), scaled with it.
void SceneRenderer::drawOverlay(const StepSnapshot& snap, const mjrRect& view) {
  const StepSnapshot& st = snap;
  const char* behaviour[3] = {"low", "medium", "high"};
  char values[256];
  std::snprintf(values, sizeof values, "%.2f s\nadmittance %s\n%s\n%s\n%s\n%.1f N", st.time_s,
                st.admittance_on ? "ON" : "off", behaviour[std::clamp(st.behaviour, 0, 2)],
                st.priority == Priority::kLocomotion ? "locomotion" : "manipulation",
                st.gripper_closed ? (st.holding_tool ? "gripper closed (holding)" : "gripper closed") : "gripper open",
                st.human_force_N.norm());
  // MuJoCo's smallest font is ~12 px: in a small view the table keeps its values and drops the
  // labels (the values name themselves: "ON", "medium", "locomotion", "open", "N").
  if (view.width < 400 || view.height < 400)
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, view, values, nullptr, &con_);
  else
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMRIGHT, view, "Time\nAdmittance\nBehaviour\nPriority\nGripper\nHuman force",
                values, &con_);
  // The button board: four squares, lit while pressed.
  const float lit[4][3] = {{0.95f, 0.15f, 0.15f}, {0.15f, 0.85f, 0.15f}, {0.2f, 0.45f, 1.0f}, {1.0f, 0.85f, 0.1f}};
  const int s = std::max(6, view.height / 24), gap = std::max(2, s / 3);
  for (int i = 0; i < 4; ++i) {
    const mjrRect r{view.left + gap + i * (s + gap), view.bottom + gap, s, s};
    const float k = st.pins[static_cast<size_t>(i)] ? 1.0f : 0.25f;
    mjr_rectangle(r, lit[i][0] * k, lit[i][1] * k, lit[i][2] * k, 1.0f);
    char label[2] = {static_cast<char>('1' + i), 0};
    mjr_text(mjFONT_NORMAL, label, &con_, static_cast<float>(r.left + s / 3) / static_cast<float>(opt_.width),
             static_cast<float>(r.bottom + s + gap) / static_cast<float>(opt_.height), 1, 1, 1);
  }
  if (st.tool_on) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPRIGHT, view, "SPRAY", nullptr, &con_);
}

void SceneRenderer::render(const StepSnapshot& snap, std::vector<uint8_t>& rgb) {
  const mjrRect full{0, 0, opt_.width, opt_.height};
  mjData* d = const_cast<mjData*>(snap.data);  // mjv_updateScene reads only
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);        // this renderer's own buffer (others may share the GL context)
  const int n = static_cast<int>(cams_.size());
  for (int i = 0; i < n; ++i) {
    mjv_updateScene(snap.model, d, &vopt_, nullptr, &cams_[static_cast<size_t>(i)], mjCAT_ALL, &scn_);
    addDecorations(snap);
    const mjrRect vp{i * opt_.width / n, 0, opt_.width / n, opt_.height};
    mjr_render(vp, &scn_, &con_);
  }
  if (opt_.overlay) drawOverlay(snap, mjrRect{0, 0, opt_.width / n, opt_.height});
  const size_t row = static_cast<size_t>(3 * opt_.width);
  flipped_.resize(row * static_cast<size_t>(opt_.height));
  mjr_readPixels(flipped_.data(), nullptr, full, &con_);
  rgb.resize(flipped_.size());
  for (int y = 0; y < opt_.height; ++y)  // OpenGL's row 0 is the bottom
    std::memcpy(rgb.data() + static_cast<size_t>(y) * row,
                flipped_.data() + static_cast<size_t>(opt_.height - 1 - y) * row, row);
}

}  // namespace mocaman
