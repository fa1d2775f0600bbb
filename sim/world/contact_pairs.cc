#include "sim/world/contact_pairs.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/world/contact_filter.h"

namespace mocaman {
namespace {

bool excluded(const mjModel* m, int signature) {
  for (int k = 0; k < m->nexclude; ++k)
    if (m->exclude_signature[k] == signature) return true;
  return false;
}

// Pair k of `p` gets geoms g1, g2 and the parameters mj_collideGeoms (MuJoCo 2.2.2) mixes for a
// dynamic pair of them, operation for operation, so that each contact's numbers are the same bits.
void setPair(mjModel* p, int k, int g1, int g2) {
  const mjModel* m = p;
  p->pair_geom1[k] = g1;
  p->pair_geom2[k] = g2;
  p->pair_signature[k] = ((m->geom_bodyid[g1] + 1) << 16) + m->geom_bodyid[g2] + 1;
  p->pair_margin[k] = mju_max(m->geom_margin[g1], m->geom_margin[g2]);
  p->pair_gap[k] = mju_max(m->geom_gap[g1], m->geom_gap[g2]);
  mjtNum* friction = p->pair_friction + 5 * k;
  mjtNum* solref = p->pair_solref + mjNREF * k;
  mjtNum* solimp = p->pair_solimp + mjNIMP * k;
  if (m->geom_priority[g1] != m->geom_priority[g2]) {
    const int gp = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    p->pair_dim[k] = m->geom_condim[gp];
    for (int i = 0; i < 3; ++i) friction[2 * i] = m->geom_friction[3 * gp + i];
    mju_copy(solref, m->geom_solref + mjNREF * gp, mjNREF);
    mju_copy(solimp, m->geom_solimp + mjNIMP * gp, mjNIMP);
  } else {
    p->pair_dim[k] = std::max(m->geom_condim[g1], m->geom_condim[g2]);
    for (int i = 0; i < 3; ++i) friction[2 * i] = mju_max(m->geom_friction[3 * g1 + i], m->geom_friction[3 * g2 + i]);
    const mjtNum s1 = m->geom_solmix[g1], s2 = m->geom_solmix[g2];
    const mjtNum mix = s1 >= mjMINVAL && s2 >= mjMINVAL ? s1 / (s1 + s2)
                       : s1 < mjMINVAL && s2 < mjMINVAL ? 0.5
                       : s1 < mjMINVAL                  ? 0.0
                                                        : 1.0;
    const mjtNum* r1 = m->geom_solref + mjNREF * g1;
    const mjtNum* r2 = m->geom_solref + mjNREF * g2;
    for (int i = 0; i < mjNREF; ++i)
      solref[i] = r1[0] > 0 && r2[0] > 0 ? mix * r1[i] + (1 - mix) * r2[i] : mju_min(r1[i], r2[i]);
    mju_scl(solimp, m->geom_solimp + mjNIMP * g1, mix, mjNIMP);
    mju_addToScl(solimp, m->geom_solimp + mjNIMP * g2, 1 - mix, mjNIMP);
  }
  friction[1] = friction[0];
  friction[3] = friction[4];
}

// Two named geoms for the placeholders' geom1/geom2 (every pair is rewritten after compiling).
bool anchorNames(const mjModel* m, std::string& a, std::string& b) {
  a.clear(), b.clear();
  for (int g = 0; g < m->ngeom && b.empty(); ++g) {
    const char* name = mj_id2name(m, mjOBJ_GEOM, g);
    if (!name || !*name) continue;
    (a.empty() ? a : b) = name;
  }
  return !b.empty();
}

// The scene's text with `count` placeholder pairs before its closing tag; empty if it has none.
std::string withPlaceholders(const std::string& path, int count, const std::string& a, const std::string& b) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string xml = text.str();
  const auto end = xml.rfind("</mujoco>");
  if (end == std::string::npos) return "";
  std::string pairs = "<contact>\n";
  for (int k = 0; k < count; ++k) pairs += "<pair geom1=\"" + a + "\" geom2=\"" + b + "\"/>\n";
  xml.insert(end, pairs + "</contact>\n");
  return xml;
}

// `xml` compiled as if it were the file at `path` (its includes and assets found beside it).
MjModelPtr compileBeside(const std::string& path, const std::string& xml) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(path).parent_path() / (fs::path(path).stem().string() + ".mocaman_pairs.xml");
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, file.filename().c_str(), static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, file.filename().c_str())]));
  char error[1024] = "";
  mjModel* m = mj_loadXML(file.c_str(), &vfs, error, sizeof(error));
  mj_deleteVFS(&vfs);
  if (!m) throw std::runtime_error(path + ": with its contact pairs: " + error);
  return MjModelPtr(m);
}

}  // namespace

std::vector<std::pair<int, int>> dynamicGeomPairs(const mjModel* m) {
  std::vector<std::pair<int, int>> pairs;
  for (int b1 = 0; b1 < m->nbody; ++b1)
    for (int b2 = b1 + 1; b2 < m->nbody; ++b2) {
      if (excluded(m, ((b1 + 1) << 16) + b2 + 1)) continue;
      for (int g1 = m->body_geomadr[b1]; g1 < m->body_geomadr[b1] + m->body_geomnum[b1]; ++g1)
        for (int g2 = m->body_geomadr[b2]; g2 < m->body_geomadr[b2] + m->body_geomnum[b2]; ++g2)
          if (!geomPairFiltered(m, g1, g2)) pairs.emplace_back(g1, g2);
    }
  return pairs;
}

MjModelPtr loadSceneModel(const std::string& path) {
  MjModelPtr dynamic = loadMjModel(path);
  std::string a, b;
  if (dynamic->npair > 0 || dynamic->opt.collision != mjCOL_ALL || mjcb_contactfilter ||
      !anchorNames(dynamic.get(), a, b))
    return dynamic;
  const std::vector<std::pair<int, int>> pairs = dynamicGeomPairs(dynamic.get());
  const std::string xml = withPlaceholders(path, static_cast<int>(pairs.size()), a, b);
  if (pairs.empty() || xml.empty()) return dynamic;
  MjModelPtr p = compileBeside(path, xml);
  if (p->npair != static_cast<int>(pairs.size()) || p->ngeom != dynamic->ngeom || p->nbody != dynamic->nbody)
    throw std::runtime_error(path + ": with its contact pairs: compiled to another model");
  for (size_t k = 0; k < pairs.size(); ++k) setPair(p.get(), static_cast<int>(k), pairs[k].first, pairs[k].second);
  p->opt.collision = mjCOL_PAIR;
  return p;
}

void disableGeomContacts(mjModel* m, const std::function<bool(int geom)>& off) {
  for (int g = 0; g < m->ngeom; ++g)
    if (off(g)) m->geom_contype[g] = m->geom_conaffinity[g] = 0;
  // Predefined pairs ignore contype, and npair cannot shrink (mj_copyModel needs the sizes it
  // was made with): back to the dynamic path, the same excludes, the filter reading the new bits.
  if (m->opt.collision == mjCOL_PAIR) m->opt.collision = mjCOL_DYNAMIC;
}

}  // namespace mocaman
