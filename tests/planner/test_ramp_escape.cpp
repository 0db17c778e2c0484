// The escapes of a robot about to be hit where it stands (planner/ramp/escape.hpp): backing off
// straight while there is room, and with escape_arcs whichever of driving on and turning away
// is hit last, never out of the free space.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "planner/ramp/escape.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The robot at rest at (x, y), heading theta, at t = 10 s.
TrajectoryState at_rest(double x, double y, double theta) {
  TrajectoryState s;
  s.t = 10.0;
  s.x = x;
  s.y = y;
  s.theta = theta;
  return s;
}

/// An obstacle of radius 0.2 m at (x, y) driving along heading theta at v, sensed at t = 10 s.
PredictedObstacle coming(double x, double y, double theta, double v) {
  BodyState b;
  b.t = 10.0;
  b.pose = {x, y, theta};
  b.v = v;
  PredictedObstacle o;
  o.footprint.circle = true;
  o.footprint.radius = 0.2;
  o.prediction = Prediction(b, PredictionParams{});
  return o;
}

/// A 3.5 m square inside walls: the centre of a robot of radius 0.2 keeps 0.25 m from them.
struct World {
  Footprint robot;
  CollisionQuery q;
  EscapeParams p;
  World() {
    robot.circle = true;
    robot.radius = 0.2;
    q.robot = &robot;
    q.margin = 0.05;
    q.lo = Vec2(0.25, 0.25);
    q.hi = Vec2(3.25, 3.25);
    p.box = KnotBox(q.lo, q.hi);
  }
};

/// First collision of a robot standing in state s over the horizon.
double standing(const TrajectoryState& s, double horizon, const std::vector<PredictedObstacle>& obs,
                const CollisionQuery& q) {
  Trajectory tr;
  tr.reset(s);
  Profile1D hold;
  hold.reset(0.0, 0.0);
  hold.add_phase(horizon, 0.0);
  tr.add_rotation(s.position(), s.theta, hold);
  tr.finish(0.05);
  return first_collision(tr, s.t, s.t + horizon, obs, q);
}

}  // namespace

TEST_CASE("backing off: straight back along the heading, as far as the free space allows", "[planner][escape]") {
  World w;
  Trajectory out;
  // In the open: 0.4 m straight back, ending at rest, heading kept.
  REQUIRE(back_off(at_rest(1.75, 1.75, 0.0), w.p, out));
  CHECK(out.end_state().position().isApprox(Vec2(1.35, 1.75), 1e-9));
  CHECK(out.end_state().theta == Approx(0.0).margin(1e-12));
  CHECK(std::abs(out.end_state().v) < 1e-9);
  // 0.15 m of room behind: that far. With its back to the wall: no backing off.
  REQUIRE(back_off(at_rest(0.4, 1.75, 0.0), w.p, out));
  CHECK(out.end_state().x == Approx(0.25));
  CHECK_FALSE(back_off(at_rest(0.27, 1.75, 0.0), w.p, out));
}

TEST_CASE("with its back to a wall and an obstacle coming at it, the robot turns away", "[planner][escape]") {
  World w;
  const TrajectoryState s = at_rest(0.27, 1.75, 0.0);
  // 0.8 m away to the front-left, coming straight at the robot at 0.3 m/s.
  const double bearing = 1.0;
  const std::vector<PredictedObstacle> obs{
      coming(0.27 + 0.8 * std::cos(bearing), 1.75 + 0.8 * std::sin(bearing), bearing + kPi, 0.3)};
  const double horizon = 1.5;
  const double hit_standing = standing(s, horizon, obs, w.q);
  REQUIRE(std::isfinite(hit_standing));  // standing is hit within the horizon
  Trajectory out;

  // Backing off only (the paper's setting): there is no room, nothing to do.
  CHECK(best_escape(s, horizon, w.p, obs, w.q, out) == -kInf);

  // Escapes: an arc to the right, away from it, clear over the horizon, inside the free space.
  w.p.arcs = true;
  CHECK(best_escape(s, horizon, w.p, obs, w.q, out) == kInf);
  REQUIRE(out.segments().size() == 1);
  CHECK(out.segments()[0].type == SegmentType::arc);
  CHECK(out.end_state().y < 1.75 - 0.1);
  CHECK(out.end_state().x > s.x);
  CHECK(std::isinf(first_collision(out, s.t, out.end_time(), {}, w.q)));

  // Head-on, turning away gains nothing over the horizon: driving on straight is hit as soon,
  // and comes first.
  const std::vector<PredictedObstacle> head_on{coming(1.07, 1.75, kPi, 0.3)};
  const double hit = best_escape(s, horizon, w.p, head_on, w.q, out);
  CHECK(hit < standing(s, horizon, head_on, w.q));
  CHECK(out.segments()[0].type == SegmentType::straight);

  // The holonomic baseline does not drive arcs: driving on is all it has.
  w.p.hybrid = false;
  CHECK(best_escape(s, horizon, w.p, obs, w.q, out) < kInf);
  REQUIRE(out.segments().size() == 1);
  CHECK(out.segments()[0].type == SegmentType::straight);
}

TEST_CASE("escapes never leave the free space, and backing off comes first when it is clear", "[planner][escape]") {
  World w;
  w.p.arcs = true;
  Trajectory out;
  // Nothing near: backing off straight is clear, and taken.
  CHECK(best_escape(at_rest(1.75, 1.75, 0.0), 1.5, w.p, {}, w.q, out) == kInf);
  CHECK(out.end_state().position().isApprox(Vec2(1.35, 1.75), 1e-9));

  // In the bottom-left corner, facing along the bottom wall, an obstacle coming at it from
  // ahead: arcs backwards and to the right would be clear but leave the free space; every
  // escape chosen stays inside.
  int cases = 0;
  for (const double dist : {0.6, 0.7, 0.8}) {
    for (double bearing = -1.5; bearing <= 1.5; bearing += 0.25) {
      const TrajectoryState s = at_rest(0.27, 0.3, 0.0);
      const std::vector<PredictedObstacle> obs{
          coming(s.x + dist * std::cos(bearing), s.y + dist * std::sin(bearing), bearing + kPi, 0.3)};
      if (best_escape(s, 1.5, w.p, obs, w.q, out) == -kInf) continue;
      ++cases;
      INFO("distance " << dist << ", bearing " << bearing);
      for (const TrajectoryState& x : out.samples()) {
        REQUIRE(x.x >= w.q.lo.x() - 1e-9);
        REQUIRE(x.y >= w.q.lo.y() - 1e-9);
      }
    }
  }
  CHECK(cases > 30);
}

TEST_CASE("of escapes that are clear, the one that keeps furthest from the obstacles", "[planner][escape]") {
  World w;
  w.p.arcs = true;
  const TrajectoryState s = at_rest(1.75, 1.75, 0.0);
  // An obstacle standing behind-left: backing off passes 5 cm from it, clear; driving on keeps
  // the 19 cm the robot has now.
  const std::vector<PredictedObstacle> obs{coming(1.35, 2.25, 0.0, 0.0)};
  Trajectory back, out;
  REQUIRE(back_off(s, w.p, back));
  const CollisionResult backing = check_collisions(back, s.t, s.t + 1.5, s.t + 1.5, obs, w.q);
  REQUIRE(backing.time == kInf);
  REQUIRE(backing.clearance == Approx(0.05).margin(1e-3));

  // Gaps measured up to 0.3 m: an escape that keeps further from it than backing off does.
  w.q.clearance_cap = 0.3;
  CHECK(best_escape(s, 1.5, w.p, obs, w.q, out) == kInf);
  const CollisionResult chosen = check_collisions(out, s.t, s.t + 1.5, s.t + 1.5, obs, w.q);
  CHECK(chosen.clearance > backing.clearance + 0.1);
  CHECK(out.end_state().x > s.x);

  // Gaps not measured (only collisions matter): every clear escape ties, and backing off comes first.
  w.q.clearance_cap = 0.0;
  CHECK(best_escape(s, 1.5, w.p, obs, w.q, out) == kInf);
  CHECK(out.end_state().position().isApprox(Vec2(1.35, 1.75), 1e-9));
}
