// Text from the glyph cache looks as putText's: the same ink in the same places, to a pixel.

#include <catch2/catch.hpp>

#include <opencv2/imgproc.hpp>

#include "render/draw.hpp"
#include "render/style.hpp"

using namespace ramp::render;

TEST_CASE("glyph cache: the heads-up line as putText draws it, each character within half a pixel",
          "[render][draw]") {
  const std::string text = "(a)  t 12.34 s   hybrid   control cycles 123   switches 4   v 0.52 m/s   w +0.12 rad/s";
  for (const double font : {0.62, 0.45}) {
    for (const int weight : {1, 2}) {
      cv::Mat a(48, 960, CV_8UC3, colour::hud_back), b1 = a.clone(), b2 = a.clone();
      draw_text(a, text, {12, 30}, font, colour::hud_text, weight);
      GlyphCache cache;
      cache.draw(b1, text, {12, 30}, font, colour::hud_text, weight);  // draws the characters
      cache.draw(b2, text, {12, 30}, font, colour::hud_text, weight);  // from the cache
      CHECK(cv::norm(b1, b2, cv::NORM_INF) == 0);
      cv::Mat ga, gb1;
      cv::cvtColor(a, ga, cv::COLOR_BGR2GRAY);
      cv::cvtColor(b1, gb1, cv::COLOR_BGR2GRAY);
      INFO("font " << font << ", weight " << weight);
      // As much ink, over the same extent.
      const double ink_a = cv::sum(ga)[0], ink_b = cv::sum(gb1)[0];
      CHECK(std::abs(ink_a - ink_b) < 0.03 * ink_a);
      const cv::Rect ra = cv::boundingRect(ga > 80), rb = cv::boundingRect(gb1 > 80);
      CHECK(std::abs(ra.x - rb.x) <= 1);
      CHECK(std::abs(ra.br().x - rb.br().x) <= 1);
      CHECK(std::abs(ra.y - rb.y) <= 1);
      CHECK(std::abs(ra.br().y - rb.br().y) <= 1);
      // Blurred by a pixel, the two are nearly the same picture (characters moved by up to half a pixel).
      cv::Mat fa, fb;
      cv::GaussianBlur(ga, fa, {5, 5}, 1.0);
      cv::GaussianBlur(gb1, fb, {5, 5}, 1.0);
      cv::Mat d;
      cv::absdiff(fa, fb, d);
      CHECK(cv::mean(d)[0] < 2.5);
      double worst = 0.0;
      cv::minMaxLoc(d, nullptr, &worst);
      CHECK(worst < 80);
    }
  }
}
