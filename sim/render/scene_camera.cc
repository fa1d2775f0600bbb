#include "sim/render/scene_camera.h"

#include <stdexcept>

namespace mocaman {

std::vector<std::string> sceneCameraNames(const mjModel* m) {
  std::vector<std::string> names;
  for (int c = 0; c < m->ncam; ++c) names.emplace_back(mj_id2name(m, mjOBJ_CAMERA, c));
  names.emplace_back("track");
  return names;
}

mjvCamera sceneCamera(const mjModel* m, const std::string& name) {
  mjvCamera cam;
  mjv_defaultCamera(&cam);
  if (name == "track") {
    cam.type = mjCAMERA_TRACKING;
    cam.trackbodyid = mj_name2id(m, mjOBJ_BODY, "base_link");
    cam.distance = 4.2;
    cam.elevation = -22;
    cam.azimuth = 125;
    return cam;
  }
  const int id = mj_name2id(m, mjOBJ_CAMERA, name.c_str());
  if (id < 0) {
    std::string known = "track";
    for (int c = 0; c < m->ncam; ++c) known += std::string(", ") + mj_id2name(m, mjOBJ_CAMERA, c);
    throw std::runtime_error("unknown camera '" + name + "' (" + known + ")");
  }
  cam.type = mjCAMERA_FIXED;
  cam.fixedcamid = id;
  return cam;
}

}  // namespace mocaman
