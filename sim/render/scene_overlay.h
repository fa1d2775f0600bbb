// What a picture of a run shows beyond MuJoCo's own geoms, shared by the offscreen video renderer
// and the interactive viewer: the decorations added to an mjvScene (paint on the wall, the
// mannequin, the human force arrow) and the 2-D overlay (time, modes, behaviour, priority, gripper,
// human force, the handle's 4 buttons lit while pressed, the spray flag).
#pragma once
#include <mujoco/mujoco.h>

#include <vector>

#include "sim/runner/step_snapshot.h"

namespace mocaman {

// MuJoCo's visual options for a picture of a run (the wall shown, frames and sites hidden).
mjvOption sceneVisualOptions();

// Adds the snapshot's decorations to a scene already filled by mjv_updateScene. It keeps which
// paint deposits it has thinned so far: one per scene that is redrawn frame after frame.
class SceneDecorations {
 public:
  void add(mjvScene& scn, const StepSnapshot& snap);

 private:
  std::vector<int> paint_kept_;  // indices of the deposits drawn (thinned)
  size_t paint_seen_ = 0;
};

// An arrow of the force `f_N` from `at`, 1 cm per newton (not drawn under 0.5 N).
void addForceArrow(mjvScene& scn, const Vec3& at, const Vec3& f_N, const float rgba[4]);

// The overlay drawn inside `view`, as much of it as fits in a tenth of the view (overlay_layout.h).
// Needs the GL context of `con` current.
void drawRunOverlay(const StepSnapshot& snap, const mjrRect& view, const mjrContext& con);

// MuJoCo's font scale for the overlay's text in a view of this size.
int overlayFontScale(int view_width, int view_height);

}  // namespace mocaman
