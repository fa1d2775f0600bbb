// The scene's collisions as MuJoCo predefined pairs (opt.collision = mjCOL_PAIR): the geom pairs
// that mj_collision's dynamic path would hand to the narrow phase (every body pair not excluded,
// every geom pair its contype/conaffinity and parent filter let through), listed once, in the
// order that path visits them (body signature, then geom ids), each with the contact parameters
// the dynamic path mixes from its two geoms. mj_collision then skips the broad phase (the eigen
// frame of every geom, the bodies' boxes, the sweep-and-prune, the pair sort) and the filter calls
// of the pairs that can never collide; every contact comes out equal, field for field and in the
// same order (tests/sim/test_contact_pairs, tests/integration/test_contact_equivalence).
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "sim/world/mj_handles.h"

namespace mocaman {

// The geom pairs (g1 in the lower body) mj_collision's dynamic path tests, in its order.
std::vector<std::pair<int, int>> dynamicGeomPairs(const mjModel* m);

// Loads an MJCF scene and, when its collisions can be predefined (no <pair> of its own, the
// default collision="all", two named geoms to anchor the placeholders), compiles it a second time
// with one placeholder <pair> per dynamic geom pair and fills those in (dynamicGeomPairs, the mixed
// parameters). Otherwise the dynamic model as loaded. Errors as loadMjModel.
MjModelPtr loadSceneModel(const std::string& path);

// Turns off every contact of the geoms `off` marks (their contype/conaffinity); a predefined
// model goes back to the dynamic path (with its excludes), which reads them.
void disableGeomContacts(mjModel* m, const std::function<bool(int geom)>& off);

}  // namespace mocaman
