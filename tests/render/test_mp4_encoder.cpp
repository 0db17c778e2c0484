// The encoder's colour conversion: BT.601 limited range with 2 x 2 chroma means, and redoing
// only the changed blocks gives the same planes as converting the frame afresh.

#include <catch2/catch.hpp>

#include <cstdint>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "render/mp4_encoder.hpp"

using namespace ramp::render;

namespace {

/// Y, U and V planes of a w x h picture, back to back.
struct Planes {
  int w, h;
  std::vector<std::uint8_t> data;
  Planes(int w_, int h_) : w(w_), h(h_), data(static_cast<std::size_t>(w_) * h_ * 3 / 2, 0) {}
  std::uint8_t* plane(int i) { return data.data() + (i == 0 ? 0 : i == 1 ? w * h : w * h + w * h / 4); }
  int convert(I420Converter& c, const cv::Mat& bgr) {
    std::uint8_t* const p[3] = {plane(0), plane(1), plane(2)};
    const int ls[3] = {w, w / 2, w / 2};
    return c.convert(bgr, p, ls);
  }
};

}  // namespace

TEST_CASE("I420 conversion: BT.601 limited range, chroma the mean of 2 x 2 pixels", "[render][encoder]") {
  cv::Mat bgr(2, 2, CV_8UC3, cv::Scalar(255, 255, 255));
  Planes p(2, 2);
  I420Converter c;
  CHECK(p.convert(c, bgr) == 1);
  for (int i = 0; i < 4; ++i) CHECK(p.plane(0)[i] == 235);  // white
  CHECK(p.plane(1)[0] == 128);
  CHECK(p.plane(2)[0] == 128);
  bgr.setTo(cv::Scalar(0, 0, 0));
  bgr.at<cv::Vec3b>(0, 0) = cv::Vec3b(255, 0, 0);  // one blue pixel of four, the rest black
  I420Converter fresh;
  p.convert(fresh, bgr);
  CHECK(p.plane(0)[0] == 41);   // blue's luma
  CHECK(p.plane(0)[1] == 16);   // black
  CHECK(p.plane(1)[0] == 156);  // 128 + (240 - 128) / 4: blue's U over four pixels
  CHECK(p.plane(2)[0] == 124);  // 128 - 18 x 255 / 4 / 256, rounded
}

TEST_CASE("I420 conversion of the changed blocks only equals a conversion afresh", "[render][encoder]") {
  const int w = 200, h = 120;  // not a whole number of blocks wide
  cv::Mat a(h, w, CV_8UC3, cv::Scalar(236, 236, 236));
  cv::line(a, {0, 10}, {199, 110}, cv::Scalar(30, 120, 205), 3, cv::LINE_AA);
  cv::Mat b = a.clone();
  cv::circle(b, {150, 30}, 12, cv::Scalar(70, 70, 215), -1, cv::LINE_AA);  // one small change
  b.at<cv::Vec3b>(h - 1, w - 1) = cv::Vec3b(1, 2, 3);                      // and the last pixel

  Planes incremental(w, h), afresh(w, h);
  I420Converter c;
  const int blocks = (w + I420Converter::kBlock - 1) / I420Converter::kBlock * (h / 2);
  CHECK(incremental.convert(c, a) == blocks);
  CHECK(incremental.convert(c, a) == 0);  // nothing changed
  const int redone = incremental.convert(c, b);
  CHECK(redone > 1);
  CHECK(redone < blocks / 4);
  I420Converter other;
  afresh.convert(other, b);
  CHECK(incremental.data == afresh.data);
}
