#include "sim/render/video_encoder.h"

#include "sim/io/io_error.h"

#include "sim/render/frame_checks.h"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <unistd.h>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace mocaman {

struct VideoEncoder::Impl {
  std::string path, tmp, codec_name;
  int w = 0, h = 0, fps = 0;
  AVFormatContext* fmt = nullptr;
  AVCodecContext* enc = nullptr;
  AVStream* stream = nullptr;
  SwsContext* sws = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* pkt = nullptr;
  long pts = 0;
  bool finished = false;
  std::string error;
  // Hand-off to the encoding thread.
  static constexpr size_t kQueue = 4;
  std::deque<std::vector<uint8_t>> queue, spare;
  std::mutex mu;
  std::condition_variable cv;
  bool closing = false;
  std::thread worker;

  void drainPackets() {
    while (avcodec_receive_packet(enc, pkt) == 0) {
      // Each frame lasts one tick: without it the MP4 edit list ends at the last frame's start
      // and players drop that frame.
      pkt->duration = 1;
      av_packet_rescale_ts(pkt, enc->time_base, stream->time_base);
      pkt->stream_index = stream->index;
      if (av_interleaved_write_frame(fmt, pkt) < 0) error = "write failed";
    }
  }
  void encode(const std::vector<uint8_t>& rgb) {
    if (av_frame_make_writable(frame) < 0) throw std::runtime_error("frame not writable");
    const uint8_t* src[1] = {rgb.data()};
    const int stride[1] = {3 * w};
    sws_scale(sws, src, stride, 0, h, frame->data, frame->linesize);
    frame->pts = pts++;
    if (avcodec_send_frame(enc, frame) < 0) error = "encoding failed";
    drainPackets();
  }
  void run() {
    for (;;) {
      std::vector<uint8_t> item;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return closing || !queue.empty(); });
        if (queue.empty()) return;
        item = std::move(queue.front());
        queue.pop_front();
      }
      cv.notify_all();
      encode(item);
      std::lock_guard<std::mutex> lock(mu);
      spare.push_back(std::move(item));
    }
  }
  void release() {
    if (enc) avcodec_free_context(&enc);
    if (frame) av_frame_free(&frame);
    if (pkt) av_packet_free(&pkt);
    if (sws) sws_freeContext(sws), sws = nullptr;
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
      fmt = nullptr;
    }
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, int fps) : impl_(new Impl) {
  Impl& m = *impl_;
  checkFrameSize(width, height);
  checkFps(fps);
  m.path = path;
  m.tmp = path + ".tmp." + std::to_string(::getpid()) + ".mp4";
  m.w = width, m.h = height, m.fps = fps;
  av_log_set_level(AV_LOG_ERROR);
  if (avformat_alloc_output_context2(&m.fmt, nullptr, "mp4", m.tmp.c_str()) < 0 || !m.fmt)
    throw std::runtime_error(path + ": cannot set up an MP4 file");
  const AVCodec* codec = avcodec_find_encoder_by_name("libx264");
  if (!codec) codec = avcodec_find_encoder(AV_CODEC_ID_H264);
  if (!codec) {
    m.release();
    throw std::runtime_error("no H.264 encoder in this libavcodec");
  }
  m.codec_name = codec->name;
  m.stream = avformat_new_stream(m.fmt, nullptr);
  m.enc = avcodec_alloc_context3(codec);
  m.enc->width = width;
  m.enc->height = height;
  m.enc->time_base = AVRational{1, fps};
  m.enc->framerate = AVRational{fps, 1};
  m.enc->pix_fmt = AV_PIX_FMT_YUV420P;
  m.enc->gop_size = 2 * fps;
  m.enc->max_b_frames = 0;  // frame-exact timing in every player, and no reordering delay
  if (m.fmt->oformat->flags & AVFMT_GLOBALHEADER) m.enc->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(m.enc->priv_data, "preset", "veryfast", 0);
  av_opt_set(m.enc->priv_data, "crf", "23", 0);
  if (avcodec_open2(m.enc, codec, nullptr) < 0) {
    m.release();
    throw std::runtime_error("cannot open the " + m.codec_name + " encoder");
  }
  avcodec_parameters_from_context(m.stream->codecpar, m.enc);
  m.stream->time_base = m.enc->time_base;
  if (avio_open(&m.fmt->pb, m.tmp.c_str(), AVIO_FLAG_WRITE) < 0) {
    m.release();
    throw std::runtime_error(path + ": cannot write here");
  }
  if (avformat_write_header(m.fmt, nullptr) < 0) {
    m.release();
    std::remove(m.tmp.c_str());
    throw std::runtime_error(path + ": cannot write the MP4 header");
  }
  m.frame = av_frame_alloc();
  m.frame->format = AV_PIX_FMT_YUV420P;
  m.frame->width = width;
  m.frame->height = height;
  av_frame_get_buffer(m.frame, 0);
  m.pkt = av_packet_alloc();
  m.sws = sws_getContext(width, height, AV_PIX_FMT_RGB24, width, height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr,
                         nullptr, nullptr);
  m.worker = std::thread([this] { impl_->run(); });
}

void VideoEncoder::push(const uint8_t* rgb) {
  Impl& m = *impl_;
  std::unique_lock<std::mutex> lock(m.mu);
  m.cv.wait(lock, [&] { return m.queue.size() < Impl::kQueue; });
  std::vector<uint8_t> buf;
  if (!m.spare.empty()) {
    buf = std::move(m.spare.front());
    m.spare.pop_front();
  }
  buf.assign(rgb, rgb + static_cast<size_t>(3 * m.w * m.h));
  m.queue.push_back(std::move(buf));
  lock.unlock();
  m.cv.notify_all();
}

void VideoEncoder::finish() {
  Impl& m = *impl_;
  if (m.finished) return;
  {
    std::lock_guard<std::mutex> lock(m.mu);
    m.closing = true;
  }
  m.cv.notify_all();
  m.worker.join();
  avcodec_send_frame(m.enc, nullptr);
  m.drainPackets();
  // A trailer or a close that fails (a full disk) leaves an MP4 no player opens: an error, the file removed.
  const bool pb_error = m.fmt->pb && m.fmt->pb->error < 0;
  const int trailer = av_write_trailer(m.fmt);
  const int closed = avio_closep(&m.fmt->pb);
  m.finished = true;
  if (m.error.empty() && (pb_error || trailer < 0 || closed < 0))
    m.error = "cannot finish the MP4 (disk full or I/O error)";
  if (!m.error.empty() || std::rename(m.tmp.c_str(), m.path.c_str()) != 0) {
    std::remove(m.tmp.c_str());
    throw IoError(m.path + ": " + (m.error.empty() ? "cannot rename the finished video" : m.error));
  }
}

long VideoEncoder::frames() const { return impl_->pts; }

VideoEncoder::~VideoEncoder() {
  Impl& m = *impl_;
  if (m.worker.joinable()) {
    {
      std::lock_guard<std::mutex> lock(m.mu);
      m.closing = true;
      m.queue.clear();
    }
    m.cv.notify_all();
    m.worker.join();
  }
  if (!m.finished) std::remove(m.tmp.c_str());
  m.release();
}

}  // namespace mocaman
