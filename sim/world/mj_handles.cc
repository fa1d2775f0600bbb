#include "sim/world/mj_handles.h"

#include <fstream>
#include <stdexcept>

namespace mocaman {

MjModelPtr loadMjModel(const std::string& path) {
  if (!std::ifstream(path).good()) throw std::runtime_error(path + ": cannot open file");
  char error[1024] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, error, sizeof(error));
  if (!m) {
    std::string msg(error);
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    throw std::runtime_error(path + ": " + (msg.empty() ? "MuJoCo could not load the model" : msg));
  }
  return MjModelPtr(m);
}

int mjIdOrThrow(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(std::string(mju_type2Str(type)) + " '" + name + "' not found in model");
  return id;
}

}  // namespace mocaman
