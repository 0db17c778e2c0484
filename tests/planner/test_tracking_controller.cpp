// Tracking controller: feedforward on the reference, feedback toward it, curvature kept.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "planner/tracking_controller.hpp"

using namespace ramp;
using namespace ramp::planner;

TEST_CASE("on the reference the command is the feedforward", "[tracking]") {
  TrackingReference r{{1, 1, 0.3}, 0.2, 0.1};
  const Twist c = track(r, {1, 1, 0.3}, Limits{}, TrackingParams{});
  CHECK(c.v == Approx(0.2));
  CHECK(c.w == Approx(0.1));
}

TEST_CASE("feedback steers toward the reference", "[tracking]") {
  const TrackingParams k;
  // reference 0.1 m ahead and 0.05 m to the left of the robot (robot faces +x)
  TrackingReference r{{1.1, 0.05, 0.0}, 0.1, 0.0};
  const Twist c = track(r, {1.0, 0.0, 0.0}, Limits{}, k);
  CHECK(c.v == Approx(0.1 + k.kx * 0.1));
  CHECK(c.w == Approx(0.1 * k.ky * 0.05));
  CHECK(c.w > 0);  // turn left
}

TEST_CASE("saturation scales both speeds together", "[tracking]") {
  Limits lim;
  TrackingReference r{{0, 0, 0}, 0.3, 2.0};  // w beyond the limit
  const Twist c = track(r, {0, 0, 0}, lim, TrackingParams{});
  CHECK(std::abs(c.w) == Approx(lim.w));
  CHECK(c.v / c.w == Approx(0.3 / 2.0));  // curvature kept
}

namespace {

/// A base whose speeds follow each command within the acceleration limits, one step of dt
/// at a time, commanded toward rest (the end of a plan's straight) from (v0, w0); the largest
/// turn rate it has while |v| < 0.01 m/s (the batch tables' turn in place).
double turn_rate_at_rest(double v0, double w0, bool keep_radius) {
  const Limits lim;
  const double dt = 0.01;
  Twist now{v0, w0};
  double worst = 0.0;
  for (int i = 0; i < 200; ++i) {
    Twist cmd{0.0, 0.0};
    if (keep_radius) cmd = keep_turning_radius(cmd, now, lim);
    now.v += std::clamp(cmd.v - now.v, -lim.a * dt, lim.a * dt);
    now.w += std::clamp(cmd.w - now.w, -lim.alpha * dt, lim.alpha * dt);
    if (std::abs(now.v) < 0.01) worst = std::max(worst, std::abs(now.w));
  }
  return worst;
}

}  // namespace

TEST_CASE("keep_turning_radius: no turn in place while a base slows to rest or reverses", "[tracking]") {
  // Speed falls at a, the turn rate only at alpha: some turn rate is left when the speed is gone.
  const std::vector<std::pair<double, double>> starts{{0.12, -0.33}, {0.3, 0.785}, {-0.1, 0.3}, {0.05, 0.6}};
  for (const auto& [v0, w0] : starts) {
    CAPTURE(v0, w0);
    // The batch tables count a turn in place where |w| > 0.1 rad/s at |v| < 0.01 m/s.
    CHECK(turn_rate_at_rest(v0, w0, false) > 0.1);
    CHECK(turn_rate_at_rest(v0, w0, true) < 0.08);
  }
}

TEST_CASE("keep_turning_radius: holds the speed on the radius while the turn rate winds down", "[tracking]") {
  const Limits lim;
  // Slower than its turn rate allows: the speed held at |w| R the way it moves, w within |v| / R.
  const Twist c = keep_turning_radius({0.0, -0.3}, {0.02, -0.3}, lim);
  CHECK(c.v == Approx(0.3 * lim.min_radius));
  CHECK(c.w == Approx(-0.02 / lim.min_radius));
  const Twist back = keep_turning_radius({0.2, 0.3}, {-0.02, 0.3}, lim);  // reversing: still backwards
  CHECK(back.v == Approx(-0.3 * lim.min_radius));
  // Within the radius: the command as it was; a turn rate beyond it cut to |v| / R.
  const Twist free = keep_turning_radius({0.3, 0.5}, {0.3, 0.5}, lim);
  CHECK(free.v == 0.3);
  CHECK(free.w == 0.5);
  const Twist tight = keep_turning_radius({0.02, 0.8}, {0.1, 0.2}, lim);
  CHECK(tight.v == 0.02);
  CHECK(tight.w == Approx(0.1 / lim.min_radius));
  // Standing: no turn rate.
  CHECK(keep_turning_radius({0.1, 0.4}, {0.0, 0.3}, lim).w == 0.0);
}
