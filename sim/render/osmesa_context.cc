#include "sim/render/osmesa_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace mocaman {

struct OsMesaContext::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
};

OsMesaContext::OsMesaContext(int width, int height) : impl_(new Impl) {
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a rendering context");
  impl_->buffer.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->ctx);
    throw std::runtime_error("OSMesa: cannot make the context current");
  }
}

OsMesaContext::~OsMesaContext() {
  if (impl_->ctx) OSMesaDestroyContext(impl_->ctx);
}

std::string OsMesaContext::renderer() const {
  const GLubyte* r = glGetString(GL_RENDERER);
  return r ? reinterpret_cast<const char*>(r) : "unknown";
}

}  // namespace mocaman
