// The viewer's keys and mouse (viewer.h lists them).
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sim/viewer/cursor_ray.h"
#include "sim/viewer/viewer.h"

namespace mocaman {
namespace {

constexpr double kMinSpeed = 1.0 / 16.0, kMaxSpeed = 8.0;
constexpr long kStepTicks = 10;  // one arrow press: 10 ms, a trajectory row at the default rate

}  // namespace

void Viewer::onKey(int key, int action, int mods) {
  (void)mods;
  const bool down = action != GLFW_RELEASE;
  if (person_ && key >= GLFW_KEY_1 && key <= GLFW_KEY_4 && action != GLFW_REPEAT) {
    intent_.buttons[static_cast<size_t>(key - GLFW_KEY_1)] = down;  // held while the key is
    return;
  }
  if (person_ && (key == GLFW_KEY_Q || key == GLFW_KEY_E) && action != GLFW_REPEAT) {
    intent_.twist = down ? (key == GLFW_KEY_Q ? 1 : -1) : 0;
    return;
  }
  if (action != GLFW_PRESS && !(action == GLFW_REPEAT && key == GLFW_KEY_RIGHT)) return;
  switch (key) {
    case GLFW_KEY_SPACE: controls_.paused = !controls_.paused; break;
    case GLFW_KEY_RIGHT:
      if (controls_.paused) controls_.step_ticks += kStepTicks;
      break;
    case GLFW_KEY_EQUAL:
    case GLFW_KEY_KP_ADD: controls_.speed = std::min(kMaxSpeed, 2.0 * controls_.speed); break;
    case GLFW_KEY_MINUS:
    case GLFW_KEY_KP_SUBTRACT: controls_.speed = std::max(kMinSpeed, 0.5 * controls_.speed); break;
    case GLFW_KEY_C: camera_ = (camera_ + 1) % cameras_.size(); break;
    case GLFW_KEY_P: want_screenshot_ = !opt_.screenshot_path.empty(); break;
    case GLFW_KEY_ESCAPE: window_.close(); break;
    default: break;
  }
}

void Viewer::onMouseButton(int button, bool pressed, int mods, double x, double y) {
  cursor_x_ = x;
  cursor_y_ = y;
  if (button == 1) {
    right_down_ = pressed;
    return;
  }
  if (!person_) return;
  if (!pressed) {
    if (intent_.dragging) tell("drag end");
    intent_.dragging = false;
    return;
  }
  double gx = 0, gy = 0;
  if (!gripPixel(&gx, &gy) || std::hypot(gx - x, gy - y) > opt_.grab_radius_px) return;
  // The drag moves in the horizontal plane through the grip, with Shift in the vertical plane
  // facing the camera.
  drag_plane_point_ = grip_;
  const mjvGLCamera eye = mjv_averageCamera(&scn_.camera[0], &scn_.camera[1]);
  const Vec3 forward(eye.forward[0], eye.forward[1], eye.forward[2]);
  const Vec3 facing = Vec3(forward.x(), forward.y(), 0).normalized();
  drag_plane_normal_ = (mods & GLFW_MOD_SHIFT) ? facing : Vec3::UnitZ();
  // The cursor's point starts at the grip (no pull at the press): its ray's hit, offset to the grip.
  grab_offset_ = Vec3::Zero();
  intent_.cursor = grip_;
  moveDrag(x, y);
  grab_offset_ = grip_ - intent_.cursor;
  intent_.cursor = grip_;
  intent_.dragging = true;
  next_drag_report_s_ = 0.0;
  char buf[128];
  std::snprintf(buf, sizeof buf, "drag start at the grip (%.3f, %.3f, %.3f)", grip_.x(), grip_.y(), grip_.z());
  tell(buf);
}

void Viewer::moveDrag(double x, double y) {
  int ww = 0, wh = 0;
  window_.windowSize(&ww, &wh);
  if (ww <= 0 || wh <= 0) return;
  const Ray ray = cursorRay(scn_, static_cast<double>(ww) / wh, x / ww, 1.0 - y / wh);
  Vec3 hit;
  if (hitPlane(ray, drag_plane_point_, drag_plane_normal_, &hit)) intent_.cursor = hit + grab_offset_;
}

void Viewer::onCursor(double x, double y) {
  const double dx = x - cursor_x_, dy = y - cursor_y_;
  cursor_x_ = x;
  cursor_y_ = y;
  if (intent_.dragging) {
    moveDrag(x, y);
    return;
  }
  mjvCamera& cam = cameras_[camera_];
  if (!right_down_ || cam.type == mjCAMERA_FIXED) return;
  int ww = 0, wh = 0;
  window_.windowSize(&ww, &wh);
  if (wh > 0) mjv_moveCamera(m_, mjMOUSE_ROTATE_V, dx / wh, dy / wh, &scn_, &cam);
}

void Viewer::onScroll(double dy) {
  mjvCamera& cam = cameras_[camera_];
  if (cam.type != mjCAMERA_FIXED) mjv_moveCamera(m_, mjMOUSE_ZOOM, 0, -0.05 * dy, &scn_, &cam);
}

}  // namespace mocaman
