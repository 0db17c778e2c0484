#pragma once
// H.264 in MP4 through FFmpeg's libavcodec (libx264) and libavformat: BGR frames in, converted
// to YUV 4:2:0, encoded with a chosen x264 preset on a few threads. OpenCV's writer offers
// neither the preset nor the threads, and its default preset took ~79% of a video's time.

#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace ramp::render {

struct EncoderOptions {
  int width{960};                    ///< [px], even
  int height{960};                   ///< [px], even
  double fps{30.0};                  ///< frames per second
  std::string preset{"veryfast"};    ///< x264 preset (ultrafast ... veryslow)
  int crf{23};                       ///< x264 constant rate factor: 0 lossless .. 51 worst
  int threads{0};                    ///< encoder threads; 0: as many as cores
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
