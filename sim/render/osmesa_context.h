// OsMesaContext: a software OpenGL context (no X server, no GPU) made current on this thread,
// for MuJoCo's offscreen renderer.
#pragma once
#include <memory>
#include <string>
#include <vector>

namespace mocaman {

class OsMesaContext {
 public:
  // Throws std::runtime_error when OSMesa cannot create or bind the context.
  OsMesaContext(int width, int height);
  ~OsMesaContext();
  OsMesaContext(const OsMesaContext&) = delete;
  OsMesaContext& operator=(const OsMesaContext&) = delete;

  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe": tells the user it is software

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocaman
