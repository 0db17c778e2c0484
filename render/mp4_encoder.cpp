#include "render/mp4_encoder.hpp"

#include <cmath>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

namespace ramp::render {

namespace {

std::string av_error(const std::string& what, int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return what + ": " + buf;
}

}  // namespace

struct Mp4Encoder::State {
  AVFormatContext* fmt{nullptr};
  AVCodecContext* codec{nullptr};
  AVStream* stream{nullptr};
  AVFrame* frame{nullptr};
  AVPacket* packet{nullptr};
  SwsContext* sws{nullptr};
  std::int64_t next_pts{0};
  bool header_written{false};
  bool closed{false};

  ~State() {
    sws_freeContext(sws);
    av_packet_free(&packet);
    av_frame_free(&frame);
    avcodec_free_context(&codec);
    if (fmt) {
      if (fmt->pb) avio_closep(&fmt->pb);
      avformat_free_context(fmt);
    }
  }

  /// Move every packet the encoder has ready into the file.
  bool drain(std::string& error) {
    while (true) {
      const int r = avcodec_receive_packet(codec, packet);
      if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) return true;
      if (r < 0) {
        error = av_error("encoding", r);
        return false;
      }
      av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
      packet->stream_index = stream->index;
      const int w = av_interleaved_write_frame(fmt, packet);
      av_packet_unref(packet);
      if (w < 0) {
        error = av_error("writing the MP4", w);
        return false;
      }
    }
  }
};

Mp4Encoder::Mp4Encoder() = default;
Mp4Encoder::~Mp4Encoder() = default;

bool Mp4Encoder::open(const std::string& path, const EncoderOptions& o, std::string& error) {
  av_log_set_level(AV_LOG_ERROR);  // no encoder statistics on stderr
  s_ = std::make_unique<State>();
  State& s = *s_;
  const AVCodec* x264 = avcodec_find_encoder_by_name("libx264");
  if (!x264) {
    error = "FFmpeg here has no libx264 encoder (Debian's libavcodec59 has it)";
    return false;
  }
  int r = avformat_alloc_output_context2(&s.fmt, nullptr, "mp4", path.c_str());
  if (r < 0 || !s.fmt) {
    error = av_error("MP4 muxer", r);
    return false;
  }
  s.stream = avformat_new_stream(s.fmt, nullptr);
  s.codec = avcodec_alloc_context3(x264);
  s.frame = av_frame_alloc();
  s.packet = av_packet_alloc();
  if (!s.stream || !s.codec || !s.frame || !s.packet) {
    error = "out of memory";
    return false;
  }
  // The frame rate as a rational with a millisecond-fine denominator (30 -> 30/1, 29.97 -> 2997/100).
  const AVRational rate = av_d2q(o.fps, 100000);
  s.codec->width = o.width;
  s.codec->height = o.height;
  s.codec->pix_fmt = AV_PIX_FMT_YUV420P;
  s.codec->time_base = av_inv_q(rate);
  s.codec->framerate = rate;
  s.codec->gop_size = static_cast<int>(std::lround(o.fps * 2.0));  // a key frame every 2 s
  s.codec->thread_count = o.threads;
  if (s.fmt->oformat->flags & AVFMT_GLOBALHEADER) s.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  av_opt_set(s.codec->priv_data, "preset", o.preset.c_str(), 0);
  av_opt_set_int(s.codec->priv_data, "crf", o.crf, 0);
  if ((r = avcodec_open2(s.codec, x264, nullptr)) < 0) {
    error = av_error("libx264 (preset " + o.preset + ")", r);
    return false;
  }
  if ((r = avcodec_parameters_from_context(s.stream->codecpar, s.codec)) < 0) {
    error = av_error("stream parameters", r);
    return false;
  }
  s.stream->time_base = s.codec->time_base;
  s.stream->avg_frame_rate = rate;
  if ((r = avio_open(&s.fmt->pb, path.c_str(), AVIO_FLAG_WRITE)) < 0) {
    error = av_error("cannot create " + path, r);
    return false;
  }
  if ((r = avformat_write_header(s.fmt, nullptr)) < 0) {
    error = av_error("MP4 header", r);
    return false;
  }
  s.header_written = true;
  s.frame->format = AV_PIX_FMT_YUV420P;
  s.frame->width = o.width;
  s.frame->height = o.height;
  if ((r = av_frame_get_buffer(s.frame, 0)) < 0) {
    error = av_error("frame buffer", r);
    return false;
  }
  s.sws = sws_getContext(o.width, o.height, AV_PIX_FMT_BGR24, o.width, o.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR,
                         nullptr, nullptr, nullptr);
  if (!s.sws) {
    error = "no BGR to YUV 4:2:0 conversion";
    return false;
  }
  return true;
}

bool Mp4Encoder::write(const cv::Mat& bgr, std::string& error) {
  State& s = *s_;
  if (bgr.type() != CV_8UC3 || bgr.cols != s.codec->width || bgr.rows != s.codec->height) {
    error = "a frame is not 8-bit BGR of the video's size";
    return false;
  }
  int r = av_frame_make_writable(s.frame);
  if (r < 0) {
    error = av_error("frame buffer", r);
    return false;
  }
  const std::uint8_t* src[1] = {bgr.data};
  const int stride[1] = {static_cast<int>(bgr.step[0])};
  sws_scale(s.sws, src, stride, 0, bgr.rows, s.frame->data, s.frame->linesize);
  s.frame->pts = s.next_pts++;
  if ((r = avcodec_send_frame(s.codec, s.frame)) < 0) {
    error = av_error("encoding", r);
    return false;
  }
  return s.drain(error);
}

bool Mp4Encoder::close(std::string& error) {
  State& s = *s_;
  if (s.closed) return true;
  s.closed = true;
  const int r = avcodec_send_frame(s.codec, nullptr);  // flush
  if (r < 0 && r != AVERROR_EOF) {
    error = av_error("flushing the encoder", r);
    return false;
  }
  if (!s.drain(error)) return false;
  const int t = av_write_trailer(s.fmt);
  if (t < 0) {
    error = av_error("MP4 index", t);
    return false;
  }
  return true;
}

}  // namespace ramp::render
