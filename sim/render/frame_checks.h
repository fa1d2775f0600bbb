// The frame checks every video path shares (CLI options, renderer, encoder): one message each.
#pragma once
#include <stdexcept>
#include <string>

namespace mocaman {

// H.264 in yuv420p needs even sizes.
inline void checkFrameSize(int width, int height) {
  if (width <= 0 || height <= 0 || width % 2 || height % 2)
    throw std::runtime_error("--size must be positive and even (got " + std::to_string(width) + "x" +
                             std::to_string(height) + ")");
}

inline void checkFps(int fps) {
  // Above 240 frames per second of simulated time a frame would come every few physics steps.
  if (fps <= 0 || fps > 240) throw std::runtime_error("--fps must be > 0 and <= 240 (got " + std::to_string(fps) + ")");
}

}  // namespace mocaman
