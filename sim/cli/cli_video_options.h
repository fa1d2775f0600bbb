// Command-line options shared by `run --video` and `render`: camera(s), size, frame rate, overlay.
#pragma once
#include <CLI/CLI.hpp>

#include <string>

#include "sim/render/video_recorder.h"

namespace mocaman {

struct VideoArgs {
  std::string path;
  std::string camera = "overview";  // NAME, "track", or NAME,NAME for side by side
  std::string size = "640x480";
  int fps = 30;
  bool no_overlay = false;  // the picture alone
};

// Adds --camera, --size, --fps, --no-overlay to a subcommand; with `video` (run's --video) they
// require it.
void addVideoOptions(CLI::App* cmd, VideoArgs& args, CLI::Option* video = nullptr);
// "WxH" (the spelling of every size option) into width and height; throws std::runtime_error
// naming `option` when it is not two integers joined by 'x'.
void parseFrameSize(const std::string& text, const char* option, int& width, int& height);
// Parses them into VideoOptions; throws std::runtime_error with a one-line reason.
VideoOptions videoOptions(const VideoArgs& args, bool progress);

}  // namespace mocaman
