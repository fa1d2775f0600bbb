// VideoEncoder: RGB frames -> H.264 (libx264) MP4, yuv420p, in-process with libavcodec /
// libavformat / libswscale. Frames are handed to an encoding thread through a short bounded
// queue, so rendering and encoding overlap and memory stays flat with the video's length. The
// file is written under a temporary name and renamed on finish(); an unfinished encoder removes it.
#pragma once
#include <cstdint>
#include <memory>
#include <string>

namespace mocaman {

class VideoEncoder {
 public:
  // Throws std::runtime_error (unwritable path, no H.264 encoder, bad size or rate).
  VideoEncoder(const std::string& path, int width, int height, int fps);
  ~VideoEncoder();
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // One frame, rows top to bottom, RGB24; copied, so the caller may reuse its buffer.
  void push(const uint8_t* rgb);
  // Drain the queue, flush the encoder, write the trailer and rename into place.
  void finish();
  long frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mocaman
