#include "sim/render/scene_renderer.h"

#include "sim/render/frame_checks.h"
#include "sim/render/scene_camera.h"
#include "sim/render/scene_overlay.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace mocaman {
namespace {
constexpr int kMaxGeoms = 8000;
}  // namespace

SceneRenderer::SceneRenderer(const mjModel* m, const RenderOptions& opt) : opt_(opt) {
  if (opt.cameras.empty() || opt.cameras.size() > 2)
    throw std::runtime_error("give one camera, or two for side by side");
  checkFrameSize(opt.width, opt.height);
  if (opt.width > m->vis.global.offwidth || opt.height > m->vis.global.offheight)
    throw std::runtime_error("--size " + std::to_string(opt.width) + "x" + std::to_string(opt.height) +
                             " exceeds the model's offscreen buffer " + std::to_string(m->vis.global.offwidth) + "x" +
                             std::to_string(m->vis.global.offheight) + " (<visual><global offwidth offheight>)");
  for (const std::string& name : opt.cameras) cams_.push_back(sceneCamera(m, name));
  vopt_ = sceneVisualOptions();
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, kMaxGeoms);
  mjr_defaultContext(&con_);
  mjr_makeContext(m, &con_, overlayFontScale(opt.width / static_cast<int>(opt.cameras.size()), opt.height));
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN) throw std::runtime_error("MuJoCo could not use its offscreen buffer");
}

SceneRenderer::~SceneRenderer() {
  mjr_freeContext(&con_);
  mjv_freeScene(&scn_);
}

void SceneRenderer::render(const StepSnapshot& snap, std::vector<uint8_t>& rgb) {
  const mjrRect full{0, 0, opt_.width, opt_.height};
  mjData* d = const_cast<mjData*>(snap.data);  // mjv_updateScene reads only
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);        // this renderer's own buffer (others may share the GL context)
  const int n = static_cast<int>(cams_.size());
  for (int i = 0; i < n; ++i) {
    mjv_updateScene(snap.model, d, &vopt_, nullptr, &cams_[static_cast<size_t>(i)], mjCAT_ALL, &scn_);
    decorations_.add(scn_, snap);
    const mjrRect vp{i * opt_.width / n, 0, opt_.width / n, opt_.height};
    mjr_render(vp, &scn_, &con_);
  }
  if (opt_.overlay) drawRunOverlay(snap, mjrRect{0, 0, opt_.width / n, opt_.height}, con_);
  const size_t row = static_cast<size_t>(3 * opt_.width);
  flipped_.resize(row * static_cast<size_t>(opt_.height));
  mjr_readPixels(flipped_.data(), nullptr, full, &con_);
  rgb.resize(flipped_.size());
  for (int y = 0; y < opt_.height; ++y)  // OpenGL's row 0 is the bottom
    std::memcpy(rgb.data() + static_cast<size_t>(y) * row,
                flipped_.data() + static_cast<size_t>(opt_.height - 1 - y) * row, row);
}

}  // namespace mocaman
