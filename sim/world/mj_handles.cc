#include "sim/world/mj_handles.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace mocaman {

namespace {
// mj_loadXML with its message folded onto one line, named `what`.
MjModelPtr loadOrThrow(const char* file, const mjVFS* vfs, const std::string& what) {
  char error[1024] = "";
  mjModel* m = mj_loadXML(file, vfs, error, sizeof(error));
  if (!m) {
    std::string msg(error);
    for (char& c : msg)
      if (c == '\n' || c == '\r') c = ' ';
    throw std::runtime_error(what + ": " + (msg.empty() ? "MuJoCo could not load the model" : msg));
  }
  return MjModelPtr(m);
}
}  // namespace

MjModelPtr loadMjModel(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw std::runtime_error(path + ": not a regular file");  // a FIFO would block MuJoCo's reader
  if (!std::ifstream(path).good()) throw std::runtime_error(path + ": cannot open file");
  return loadOrThrow(path.c_str(), nullptr, path);
}

MjModelPtr loadMjModelFromString(const std::string& xml, const std::string& what) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  mj_makeEmptyFileVFS(&vfs, "model.xml", static_cast<int>(xml.size()));
  std::copy(xml.begin(), xml.end(), static_cast<char*>(vfs.filedata[mj_findFileVFS(&vfs, "model.xml")]));
  try {
    MjModelPtr m = loadOrThrow("model.xml", &vfs, what);
    mj_deleteVFS(&vfs);
    return m;
  } catch (...) {
    mj_deleteVFS(&vfs);
    throw;
  }
}

int mjIdOrThrow(const mjModel* m, mjtObj type, const std::string& name) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error(std::string(mju_type2Str(type)) + " '" + name + "' not found in model");
  return id;
}

}  // namespace mocaman
