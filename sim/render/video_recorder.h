// VideoRecorder: the run observer that takes a frame at every 1/fps of simulated time, renders
// it and streams it to the encoder, with progress on a terminal.
#pragma once
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "sim/render/osmesa_context.h"
#include "sim/render/scene_renderer.h"
#include "sim/render/video_encoder.h"
#include "sim/runner/step_snapshot.h"

namespace mocaman {

struct VideoOptions {
  std::string path;
  RenderOptions render;
  int fps = 30;
  bool progress = false;
};

class VideoRecorder : public RunObserver {
 public:
  // Creates the GL context, renderer and encoder (all checks happen here, before the run).
  VideoRecorder(const mjModel* m, const VideoOptions& options, double duration_s);
  void onStep(const StepSnapshot& snapshot) override;
  void finish();  // closes the file under its final name
  const std::string& glRenderer() const { return gl_renderer_; }
  long frames() const { return frames_; }

 private:
  VideoOptions opt_;
  std::unique_ptr<OsMesaContext> gl_;
  std::unique_ptr<SceneRenderer> renderer_;
  std::unique_ptr<VideoEncoder> encoder_;
  std::string gl_renderer_;
  std::vector<uint8_t> rgb_;
  long frames_ = 0, total_frames_ = 0;
  std::chrono::steady_clock::time_point t0_, last_print_;
};

}  // namespace mocaman
