#include "sim/world/contact_filter.h"

namespace mocaman {

std::vector<std::pair<int, int>> excludedBodyPairs(const mjModel* m) {
  // mj_collision's signature of a body pair: ((b1 + 1) << 16) + (b2 + 1), b1 < b2
  std::vector<std::pair<int, int>> pairs;
  for (int k = 0; k < m->nexclude; ++k) {
    const int s = m->exclude_signature[k];
    pairs.emplace_back((s >> 16) - 1, (s & 0xFFFF) - 1);
  }
  return pairs;
}

MjModelPtr withAllPairs(const mjModel* m) {
  MjModelPtr copy(mj_copyModel(nullptr, m));
  // Below every real signature: mj_collision's scan steps over them and never finds a match.
  for (int k = 0; k < copy->nexclude; ++k) copy->exclude_signature[k] = -1;
  // A predefined model (contact_pairs.h) goes back to the broad phase; its pairs are ignored there.
  if (copy->opt.collision == mjCOL_PAIR) copy->opt.collision = mjCOL_DYNAMIC;
  return copy;
}

bool geomPairFiltered(const mjModel* m, int g1, int g2) {
  if (!(m->geom_contype[g1] & m->geom_conaffinity[g2]) && !(m->geom_contype[g2] & m->geom_conaffinity[g1])) return true;
  const int w1 = m->body_weldid[m->geom_bodyid[g1]], w2 = m->body_weldid[m->geom_bodyid[g2]];
  if (w1 == w2) return true;
  const bool filterparent = !(m->opt.disableflags & mjDSBL_FILTERPARENT) && w1 && w2;
  return filterparent && (w1 == m->body_weldid[m->body_parentid[w2]] || w2 == m->body_weldid[m->body_parentid[w1]]);
}

bool filteredAnyway(const mjModel* m, int body1, int body2) {
  for (int g1 = m->body_geomadr[body1]; g1 < m->body_geomadr[body1] + m->body_geomnum[body1]; ++g1)
    for (int g2 = m->body_geomadr[body2]; g2 < m->body_geomadr[body2] + m->body_geomnum[body2]; ++g2)
      if (!geomPairFiltered(m, g1, g2)) return false;
  return true;
}

}  // namespace mocaman
