// Viewer: the window's side of `mocaman view`. It draws the world of a run that LivePhysics
// advances on its own thread (MuJoCo's mjv_/mjr_ renderer in the window's OpenGL context, with
// the decorations and overlay of the videos), and turns keys and mouse into the physics' controls
// (pause, step, speed) and, in an interactive session, into the person's hand (person_input.h).
// Keys: space pause, right arrow step 10 ms, +/- speed x2 / /2, C next camera, P screenshot,
// Esc quit; interactive: 1-4 the handle's buttons (held), Q/E twist, left drag on the handle pulls.
// Right drag and the wheel move the free and tracking cameras.
#pragma once
#include <mujoco/mujoco.h>

#include <cstdio>
#include <string>
#include <vector>

#include "sim/render/scene_overlay.h"
#include "sim/viewer/glfw_window.h"
#include "sim/viewer/live_physics.h"
#include "sim/viewer/person_input.h"

namespace mocaman {

struct ViewerOptions {
  int width = 640, height = 480;
  std::string camera = "overview";
  std::string screenshot_path;   // where P writes a PPM (empty: P does nothing)
  FILE* status = nullptr;        // one line per change worth telling (grabs, modes), or none
  double grab_radius_px = 40.0;  // a left press this close to the grip's image grabs the handle
};

struct ViewerSummary {
  long frames = 0;
  double wall_s = 0.0;
  double fps() const { return wall_s > 0 ? static_cast<double>(frames) / wall_s : 0.0; }
};

class Viewer : public WindowHandler {
 public:
  // `person` is null for a scripted run (watching only).
  Viewer(const Run& run, LivePhysics& physics, PersonInput* person, const ViewerOptions& options);
  ~Viewer() override;
  ViewerSummary loop();  // until the window closes

  void onKey(int key, int action, int mods) override;
  void onMouseButton(int button, bool pressed, int mods, double x, double y) override;
  void onCursor(double x, double y) override;
  void onScroll(double dy) override;

 private:
  void frame();
  void sceneUnderLock();  // the physics' state into the scene, the person's intent into the physics
  void overlay(const mjrRect& view);
  void moveDrag(double x, double y);
  bool gripPixel(double* x, double* y) const;  // window pixels, from the top left
  void screenshot(const mjrRect& view);
  void tell(const char* what);
  void tellDrag();

  const Run& run_;
  const mjModel* m_;
  LivePhysics& physics_;
  PersonInput* person_;
  ViewerOptions opt_;
  GlfwWindow window_;
  mjvScene scn_;
  mjvOption vopt_;
  mjrContext con_;
  SceneDecorations decorations_;
  std::vector<std::string> camera_names_;
  std::vector<mjvCamera> cameras_;
  size_t camera_ = 0;
  // What the window holds between frames (handed to the physics under its mutex).
  PhysicsControls controls_;
  PersonIntent intent_;
  StepSnapshot snap_;  // the last frame's copy (its pointers are not used outside the mutex)
  PacingStats pacing_;
  bool ended_ = false;
  Vec3 grip_ = Vec3::Zero();
  ExternalHandInput hand_;
  Vec3 drag_plane_normal_ = Vec3::UnitZ();
  Vec3 drag_plane_point_ = Vec3::Zero();
  Vec3 grab_offset_ = Vec3::Zero();  // from the press's hit on the drag plane to the grip
  double cursor_x_ = 0, cursor_y_ = 0;
  bool right_down_ = false, want_screenshot_ = false;
  double fps_ = 0.0;
  double next_drag_report_s_ = 0.0;
};

}  // namespace mocaman
