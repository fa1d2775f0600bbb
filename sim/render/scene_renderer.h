// SceneRenderer: draws one video frame of a running scenario with MuJoCo's renderer into its
// offscreen buffer: the chosen camera(s) (side by side when two), the decorations the physics
// does not have and the overlay (scene_overlay.h). It sees a run only through the snapshot the
// runner fills after each step.
#pragma once
#include <mujoco/mujoco.h>

#include <cstdint>
#include <string>
#include <vector>

#include "sim/render/scene_overlay.h"
#include "sim/runner/step_snapshot.h"

namespace mocaman {

struct RenderOptions {
  int width = 640, height = 480;
  std::vector<std::string> cameras = {"overview"};  // model cameras or "track"; two = side by side
  bool overlay = true;  // modes table, buttons, spray flag: scaled to one view and drawn inside it
};

class SceneRenderer {
 public:
  // Needs a current GL context. Throws std::runtime_error for an unknown camera or a size beyond
  // the model's offscreen buffer (<visual><global offwidth offheight>).
  SceneRenderer(const mjModel* m, const RenderOptions& options);
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders the snapshot's state (its model is the run's copy of the one given to the
  // constructor); `rgb` gets width*height*3 bytes, rows top to bottom.
  void render(const StepSnapshot& snap, std::vector<uint8_t>& rgb);

 private:
  RenderOptions opt_;
  mjvScene scn_;
  mjvOption vopt_;
  mjrContext con_;
  std::vector<mjvCamera> cams_;
  std::vector<uint8_t> flipped_;
  SceneDecorations decorations_;
};

}  // namespace mocaman
