// Decodes an MP4 with libavformat/libavcodec for the video tests: frame count, size, RGB frames.
#pragma once
extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <cstdint>
#include <string>
#include <vector>

namespace mocaman::test {

struct DecodedVideo {
  int width = 0, height = 0;
  double fps = 0.0, duration_s = 0.0;
  std::string codec;
  std::vector<std::vector<uint8_t>> frames;  // RGB24, rows top to bottom
  std::string error;
};

inline DecodedVideo decodeVideo(const std::string& path, bool keep_frames = true) {
  DecodedVideo v;
  AVFormatContext* fmt = nullptr;
  if (avformat_open_input(&fmt, path.c_str(), nullptr, nullptr) < 0) return v.error = "cannot open", v;
  avformat_find_stream_info(fmt, nullptr);
  const int s = av_find_best_stream(fmt, AVMEDIA_TYPE_VIDEO, -1, -1, nullptr, 0);
  if (s < 0) return v.error = "no video stream", v;
  AVStream* st = fmt->streams[s];
  const AVCodec* codec = avcodec_find_decoder(st->codecpar->codec_id);
  AVCodecContext* dec = avcodec_alloc_context3(codec);
  avcodec_parameters_to_context(dec, st->codecpar);
  avcodec_open2(dec, codec, nullptr);
  v.codec = codec->name;
  v.width = dec->width;
  v.height = dec->height;
  v.fps = av_q2d(st->avg_frame_rate);
  v.duration_s = fmt->duration > 0 ? static_cast<double>(fmt->duration) / AV_TIME_BASE : 0.0;
  AVPacket* pkt = av_packet_alloc();
  AVFrame* frame = av_frame_alloc();
  SwsContext* sws = nullptr;
  auto take = [&] {
    while (avcodec_receive_frame(dec, frame) == 0) {
      if (!keep_frames) {
        v.frames.emplace_back();
        continue;
      }
      if (!sws)
        sws = sws_getContext(frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
                             frame->height, AV_PIX_FMT_RGB24, SWS_BILINEAR, nullptr, nullptr, nullptr);
      std::vector<uint8_t> rgb(static_cast<size_t>(3 * frame->width * frame->height));
      uint8_t* dst[1] = {rgb.data()};
      const int stride[1] = {3 * frame->width};
      sws_scale(sws, frame->data, frame->linesize, 0, frame->height, dst, stride);
      v.frames.push_back(std::move(rgb));
    }
  };
  while (av_read_frame(fmt, pkt) >= 0) {
    if (pkt->stream_index == s) avcodec_send_packet(dec, pkt), take();
    av_packet_unref(pkt);
  }
  avcodec_send_packet(dec, nullptr);
  take();
  sws_freeContext(sws);
  av_frame_free(&frame);
  av_packet_free(&pkt);
  avcodec_free_context(&dec);
  avformat_close_input(&fmt);
  return v;
}

}  // namespace mocaman::test
