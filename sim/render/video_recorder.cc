#include "sim/render/video_recorder.h"

#include <cmath>
#include <cstdio>

#include "sim/render/frame_checks.h"

namespace mocaman {

VideoRecorder::VideoRecorder(const mjModel* m, const VideoOptions& o, double duration_s) : opt_(o) {
  checkFps(o.fps);  // before the GL context: the cheap check first
  gl_ = std::make_unique<OsMesaContext>(std::max(64, o.render.width), std::max(64, o.render.height));
  gl_renderer_ = gl_->renderer();
  renderer_ = std::make_unique<SceneRenderer>(m, o.render);
  encoder_ = std::make_unique<VideoEncoder>(o.path, o.render.width, o.render.height, o.fps);
  total_frames_ = std::lround(duration_s * o.fps);
  t0_ = last_print_ = std::chrono::steady_clock::now();
}

void VideoRecorder::onStep(const StepSnapshot& snap) {
  // Frame k shows the state at t = k / fps (t is the time after the step just taken).
  if (frames_ >= total_frames_ || snap.time_s + 1e-9 < static_cast<double>(frames_) / opt_.fps) return;
  renderer_->render(snap, rgb_);
  encoder_->push(rgb_.data());
  ++frames_;
  if (opt_.progress) {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_print_ > std::chrono::milliseconds(500) || frames_ == total_frames_) {
      last_print_ = now;
      const double el = std::chrono::duration<double>(now - t0_).count();
      std::fprintf(stderr, "\r  frames %ld / %ld   %.1f fps ", frames_, total_frames_,
                   el > 0 ? static_cast<double>(frames_) / el : 0.0);
      std::fflush(stderr);
    }
  }
}

void VideoRecorder::finish() {
  encoder_->finish();
  if (opt_.progress) std::fprintf(stderr, "\n");
}

}  // namespace mocaman
