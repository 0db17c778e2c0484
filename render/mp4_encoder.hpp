#pragma once
// H.264 in MP4 through FFmpeg's libavcodec (libx264) and libavformat: BGR frames in, converted
// to YUV 4:2:0, encoded with a chosen x264 preset on a few threads. OpenCV's writer offers
// neither the preset nor the threads, and its default preset took ~79% of a video's time.
// A video's frames differ little from one to the next (the world stays, a few things move):
// the conversion redoes only the blocks that changed.

#include <cstdint>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace ramp::render {

struct EncoderOptions {
  int width{960};                    ///< [px], even
  int height{960};                   ///< [px], even
  double fps{30.0};                  ///< frames per second
  std::string preset{"ultrafast"};   ///< x264 preset (ultrafast ... veryslow)
  int crf{23};                       ///< x264 constant rate factor: 0 lossless .. 51 worst
  int threads{0};                    ///< encoder threads; 0: as many as cores
};

/// 8-bit BGR to YUV 4:2:0: BT.601, limited range (16..235), each chroma sample the mean of its
/// 2 x 2 pixels, as swscale's default. Converts only the blocks of 32 x 2 px that differ from
/// the frame it converted last; the planes must still hold what it wrote then.
class I420Converter {
 public:
  static constexpr int kBlock = 32;  ///< [px] of a block's width; a block is 2 rows high

  /// Convert `bgr` (even width and height) into planes Y, U, V with their line sizes [bytes].
  /// Returns the number of blocks converted (all of them the first time or at a new size).
  int convert(const cv::Mat& bgr, std::uint8_t* const planes[3], const int linesize[3]);

 private:
  cv::Mat last_;  ///< the frame converted last
};

class Mp4Encoder {
 public:
  Mp4Encoder();
  ~Mp4Encoder();
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  /// Create `path` and get ready for frames; false and `error` set on failure.
  bool open(const std::string& path, const EncoderOptions& options, std::string& error);
  /// Encode one 8-bit BGR frame of the opened size; false and `error` set on failure.
  bool write(const cv::Mat& bgr, std::string& error);
  /// Flush the encoder and write the MP4 index; false and `error` set on failure.
  bool close(std::string& error);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ramp::render
