// The robot's collision filter (models/moca/moca.xml, models/props: <contact><exclude>): body pairs
// whose geoms can never touch are excluded so that mj_collision skips them before looping over
// their geoms. The same model without its excludes, for the all-pairs comparison (tests/sim/
// test_contact_filter proves the excluded pairs apart; the bench and the equivalence test run both).
#pragma once
#include <utility>
#include <vector>

#include "sim/world/mj_handles.h"

namespace mocaman {

// The body pairs a compiled model excludes (body ids, first < second).
std::vector<std::pair<int, int>> excludedBodyPairs(const mjModel* m);

// A copy of `m` that tests every body pair: its exclude signatures are made unmatchable, so the
// broad phase hands every overlapping pair to the geom loop as if the model had no <exclude>.
MjModelPtr withAllPairs(const mjModel* m);

// MuJoCo 2.2.2's mj_contactFilter for a dynamic geom pair (engine_collision_driver.c): true when
// contype/conaffinity, one weld body or the parent filter keep the two geoms from colliding.
bool geomPairFiltered(const mjModel* m, int g1, int g2);

// True when no geom pair of the two bodies can pass MuJoCo's own filter (contype/conaffinity,
// same or parent weld body with filterparent on) or a body has no geoms: excluding the pair
// cannot change any contact.
bool filteredAnyway(const mjModel* m, int body1, int body2);

}  // namespace mocaman
