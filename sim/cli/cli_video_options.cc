#include "sim/cli/cli_video_options.h"

#include <stdexcept>

#include "sim/render/frame_checks.h"

namespace mocaman {

void addVideoOptions(CLI::App* cmd, VideoArgs& a, CLI::Option* video) {
  CLI::Option* opts[] = {
      cmd->add_option("--camera", a.camera,
                      "camera name, 'track' (follows the robot), or two names 'a,b' side by side"),
      cmd->add_option("--size", a.size, "frame size WxH (even, within the model's offscreen buffer)"),
      cmd->add_option("--fps", a.fps, "frames per second of simulated time (1-240)"),
      cmd->add_flag("--no-overlay", a.no_overlay,
                    "the picture alone, without the overlay (modes table, buttons, spray flag)")};
  if (video)  // `run`: without --video they would be silently ignored
    for (CLI::Option* o : opts) o->needs(video);
}

void parseFrameSize(const std::string& text, const char* option, int& width, int& height) {
  const auto x = text.find('x');
  try {
    if (x == std::string::npos) throw std::invalid_argument("x");
    size_t used_w = 0, used_h = 0;
    width = std::stoi(text.substr(0, x), &used_w);
    height = std::stoi(text.substr(x + 1), &used_h);
    if (used_w != x || x + 1 + used_h != text.size()) throw std::invalid_argument("trailing characters");
  } catch (const std::exception&) {
    throw std::runtime_error(std::string(option) + " " + text + ": expected WxH, e.g. 640x480");
  }
}

VideoOptions videoOptions(const VideoArgs& a, bool progress) {
  VideoOptions o;
  o.path = a.path;
  o.fps = a.fps;
  o.progress = progress;
  checkFps(a.fps);
  parseFrameSize(a.size, "--size", o.render.width, o.render.height);
  o.render.overlay = !a.no_overlay;
  o.render.cameras.clear();
  for (size_t start = 0;;) {
    const auto comma = a.camera.find(',', start);
    o.render.cameras.push_back(a.camera.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return o;
}

}  // namespace mocaman
