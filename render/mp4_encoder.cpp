#include "render/mp4_encoder.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/error.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
}

namespace ramp::render {

namespace {

std::string av_error(const std::string& what, int code) {
  char buf[AV_ERROR_MAX_STRING_SIZE] = {0};
  av_strerror(code, buf, sizeof buf);
  return what + ": " + buf;
}

/// BT.601 limited-range luma of one pixel, 8-bit coefficients (swscale's differ by at most 1).
inline std::uint8_t luma(const std::uint8_t* bgr) {
  return static_cast<std::uint8_t>(((66 * bgr[2] + 129 * bgr[1] + 25 * bgr[0] + 128) >> 8) + 16);
}

/// One block: pixels [x0, x1) of rows a and b (b the row below a) into Y rows ya, yb and chroma u, v.
void convert_block(const std::uint8_t* a, const std::uint8_t* b, int x0, int x1, std::uint8_t* ya, std::uint8_t* yb,
                   std::uint8_t* u, std::uint8_t* v) {
  constexpr int kBias = (128 << 10) + 512;  // chroma offset and rounding, over 4 pixels' sums
  for (int x = x0; x < x1; x += 2) {
    const std::uint8_t* p = a + 3 * x;
    const std::uint8_t* q = b + 3 * x;
    ya[x] = luma(p);
    ya[x + 1] = luma(p + 3);
    yb[x] = luma(q);
    yb[x + 1] = luma(q + 3);
    const int bs = p[0] + p[3] + q[0] + q[3], gs = p[1] + p[4] + q[1] + q[4], rs = p[2] + p[5] + q[2] + q[5];
    u[x / 2] = static_cast<std::uint8_t>((-38 * rs - 74 * gs + 112 * bs + kBias) >> 10);
    v[x / 2] = static_cast<std::uint8_t>((112 * rs - 94 * gs - 18 * bs + kBias) >> 10);
  }
}

}  // namespace

int I420Converter::convert(const cv::Mat& bgr, std::uint8_t* const planes[3], const int linesize[3]) {
  const bool all = last_.size() != bgr.size() || last_.type() != bgr.type();
  if (all) last_.create(bgr.size(), bgr.type());
  const int w = bgr.cols;
  const std::size_t row = static_cast<std::size_t>(w) * 3;
  int converted = 0;
  for (int y = 0; y + 1 < bgr.rows; y += 2) {
    const std::uint8_t* a = bgr.ptr<std::uint8_t>(y);
    const std::uint8_t* b = bgr.ptr<std::uint8_t>(y + 1);
    std::uint8_t* la = last_.ptr<std::uint8_t>(y);
    std::uint8_t* lb = last_.ptr<std::uint8_t>(y + 1);
    if (!all && std::memcmp(a, la, row) == 0 && std::memcmp(b, lb, row) == 0) continue;
    std::uint8_t* ya = planes[0] + static_cast<std::ptrdiff_t>(y) * linesize[0];
    std::uint8_t* u = planes[1] + static_cast<std::ptrdiff_t>(y / 2) * linesize[1];
    std::uint8_t* v = planes[2] + static_cast<std::ptrdiff_t>(y / 2) * linesize[2];
    for (int x0 = 0; x0 < w; x0 += kBlock) {
      const int x1 = std::min(w, x0 + kBlock);
      const std::size_t at = static_cast<std::size_t>(x0) * 3, len = static_cast<std::size_t>(x1 - x0) * 3;
      if (!all && std::memcmp(a + at, la + at, len) == 0 && std::memcmp(b + at, lb + at, len) == 0) continue;
      std::memcpy(la + at, a + at, len);
      std::memcpy(lb + at, b + at, len);
      convert_block(a, b, x0, x1, ya, ya + linesize[0], u, v);
      ++converted;
    }
  }
  return converted;
}

struct Mp4Encoder::State {
  AVFormatContext* fmt{nullptr};
  AVCodecContext* codec{nullptr};
  AVStream* stream{nullptr};
  AVFrame* frame{nullptr};
  AVPacket* packet{nullptr};
  std::size_t frame_bytes{0};  ///< one YUV 4:2:0 picture, its planes back to back
  I420Converter converter;
  std::int64_t next_pts{0};
  bool header_written{false};
  bool closed{false};

  ~State() {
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

  /// Make the frame's picture writable and its own, keeping what it holds (the converter
  /// redoes only what changed): a copy when the encoder still holds it. Y, U and V back to back.
  bool own_buffer(int width, int height) {
    if (frame->buf[0] && av_buffer_is_writable(frame->buf[0])) return true;
    if (frame->buf[0] ? av_buffer_make_writable(&frame->buf[0]) < 0
                      : !(frame->buf[0] = av_buffer_alloc(frame_bytes + AV_INPUT_BUFFER_PADDING_SIZE)))
      return false;
    std::uint8_t* y = frame->buf[0]->data;
    const std::size_t pixels = static_cast<std::size_t>(width) * height;
    frame->data[0] = y;
    frame->data[1] = y + pixels;
    frame->data[2] = y + pixels + pixels / 4;
    frame->linesize[0] = width;
    frame->linesize[1] = frame->linesize[2] = width / 2;
    return true;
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
  // Variance adaptive quantisation, x264's default that ultrafast alone turns off: for the same
  // CPU time, a third smaller file at the same crf (2.6 MB instead of 3.8 MB for the paper
  // scenario's 15.6 s at 960x960, SSIM 0.998 to a lossless encoding).
  av_opt_set_int(s.codec->priv_data, "aq-mode", 1, 0);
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
  s.frame_bytes = static_cast<std::size_t>(o.width) * o.height * 3 / 2;
  if (!s.own_buffer(o.width, o.height)) {
    error = "out of memory";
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
  if (!s.own_buffer(bgr.cols, bgr.rows)) {
    error = "out of memory";
    return false;
  }
  s.converter.convert(bgr, s.frame->data, s.frame->linesize);
  s.frame->pts = s.next_pts++;
  int r;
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
