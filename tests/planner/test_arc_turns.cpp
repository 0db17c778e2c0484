// arc_turns: where the hybrid builders would turn in place once under way, an arc of the turning
// radius toward the next knot. The arc's geometry (arc_toward), and random hybrid conversions
// and transitions with it: the same continuity and limit checks as without, at rest at the goal,
// and no turn in place left.

#include <catch2/catch.hpp>

#include <cmath>

#include "planner/rng.hpp"
#include "planner/trajectory_builder.hpp"
#include "planner/trajectory_builder_detail.hpp"
#include "trajectory_checks.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

using test::random_path;

/// Turns in place by more than 1e-6 rad.
int turns_in_place(const Trajectory& tr) {
  int n = 0;
  for (const Segment& s : tr.segments()) n += s.type == SegmentType::rotate && std::abs(s.profile.end().p) > 1e-6;
  return n;
}

/// A random pose in [-1, 1]^2 and a random target; the target's side of the heading (+1 left)
/// and the unit normal to the left.
struct ArcCase {
  Vec2 pos, target, left;
  double theta;
  int side;
};
ArcCase draw_case(Rng& rng) {
  ArcCase k;
  k.pos = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
  k.theta = rng.uniform(-kPi, kPi);
  k.target = Vec2(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
  const Vec2 e(std::cos(k.theta), std::sin(k.theta)), d = k.target - k.pos;
  k.side = e.x() * d.y() - e.y() * d.x() >= 0.0 ? 1 : -1;
  k.left = Vec2(-e.y(), e.x());
  return k;
}

}  // namespace

TEST_CASE("arc_turns: the arc ends heading at its target, on its turning circle", "[trajectory][random]") {
  Rng rng(2026);
  const double r = 0.21;
  int near = 0, far = 0;
  for (int i = 0; i < 20000; ++i) {
    const ArcCase k = draw_case(rng);
    const Vec2 pos = k.pos, target = k.target, left = k.left;
    const double theta = k.theta;
    const int side = k.side;
    const bool in_near = (target - (pos + left * (side * r))).norm() <= r;
    detail::ArcTurn arc;
    INFO("case " << i);
    REQUIRE(detail::arc_toward(pos, theta, target, r, arc));
    // Toward the target's side unless the target is inside that turning circle.
    const int turned = arc.curvature > 0.0 ? 1 : -1;
    CHECK(turned == (in_near ? -side : side));
    (in_near ? far : near) += 1;
    CHECK(std::abs(arc.curvature) == Approx(1.0 / r));
    CHECK(arc.length >= 0.0);
    CHECK(arc.length < 2.0 * kPi * r);
    // The end: the circle's point reached after `length`, heading turned by length * curvature,
    // pointing at the target.
    const Vec2 c = pos + left * (turned * r);
    CHECK((arc.end - c).norm() == Approx(r).epsilon(1e-9));
    CHECK(std::abs(wrap_angle(arc.heading - (theta + arc.length * arc.curvature))) < 1e-9);
    const Vec2 h(std::cos(arc.heading), std::sin(arc.heading)), g = target - arc.end;
    CHECK(std::abs(h.x() * g.y() - h.y() * g.x()) < 1e-9);
    CHECK(h.dot(g) > 0.0);
    // The tangent's length from the end: sqrt(|target - c|^2 - r^2).
    CHECK(g.norm() == Approx(std::sqrt((target - c).squaredNorm() - r * r)).epsilon(1e-9));
  }
  CHECK(near > 10000);
  CHECK(far > 100);
  // The two turning circles touch only at the robot: no arc reaches a target there.
  detail::ArcTurn arc;
  CHECK_FALSE(detail::arc_toward({0.5, 0.5}, 1.0, {0.5, 0.5}, r, arc));
  CHECK_FALSE(detail::arc_toward({0.0, 0.0}, 0.0, {1.0, 1.0}, 0.0, arc));  // no radius
}

TEST_CASE("arc_turns: backwards, the arc ends heading at its target, the heading turned toward it",
          "[trajectory][random]") {
  Rng rng(2027);
  const double r = 0.21;
  for (int i = 0; i < 20000; ++i) {
    const ArcCase k = draw_case(rng);
    const Vec2 pos = k.pos, target = k.target, left = k.left;
    const double theta = k.theta;
    const int side = k.side;
    detail::ArcTurn arc;
    INFO("case " << i);
    REQUIRE(detail::arc_toward(pos, theta, target, r, arc, true));
    // The centre away from the target; in reverse the heading turns toward it.
    CHECK(arc.curvature == Approx(-side / r));
    CHECK(arc.length >= 0.0);
    CHECK(arc.length < 2.0 * kPi * r);
    const Vec2 c = pos - left * (side * r);
    CHECK((arc.end - c).norm() == Approx(r).epsilon(1e-9));
    // Driven a distance of -length: the heading turns by -length * curvature, and the end is
    // the circle's point reached going round the other way.
    CHECK(std::abs(wrap_angle(arc.heading - (theta - arc.length * arc.curvature))) < 1e-9);
    const double a_end = std::atan2(pos.y() - c.y(), pos.x() - c.x()) - arc.length * arc.curvature;
    CHECK((arc.end - (c + Vec2(std::cos(a_end), std::sin(a_end)) * r)).norm() < 1e-9);
    const Vec2 h(std::cos(arc.heading), std::sin(arc.heading)), g = target - arc.end;
    CHECK(std::abs(h.x() * g.y() - h.y() * g.x()) < 1e-9);
    CHECK(h.dot(g) > 0.0);
    // The first such point: at no shorter arc does the heading point at the target.
    for (int j = 1; j < 20; ++j) {
      const double s = arc.length * j / 20.0;
      const double a = std::atan2(pos.y() - c.y(), pos.x() - c.x()) - s * arc.curvature;
      const Vec2 at = c + Vec2(std::cos(a), std::sin(a)) * r;
      const double err = wrap_angle(std::atan2(target.y() - at.y(), target.x() - at.x()) - (theta - s * arc.curvature));
      CHECK(side * err > -1e-9);
    }
  }
  detail::ArcTurn arc;
  CHECK_FALSE(detail::arc_toward({0.5, 0.5}, 1.0, {0.5, 0.5}, r, arc, true));
  CHECK_FALSE(detail::arc_toward({0.0, 0.0}, 0.0, {1.0, 1.0}, 0.0, arc, true));
}

TEST_CASE("arc_turns: random hybrid conversions and transitions keep their checks and stop turning in place",
          "[trajectory][random]") {
  const Limits lim;
  TrajectoryParams prm;
  prm.slow_curves = true;
  prm.curve_every_knot = true;
  prm.skip_tight_knots = GENERATE(false, true);
  Rng rng(4711);
  Trajectory tr, cur;
  int builds = 0, turning[2] = {0, 0}, arcs = 0, failures = 0;
  for (int i = 0; i < 3000 && failures < 10; ++i) {
    const Vec2 start(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, start, 4);
    const double theta = rng.uniform(-kPi, kPi);
    const double v = rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, lim.v);
    const TrajectoryState s0 = test::state(rng.uniform(0.0, 100.0), start.x(), start.y(), theta, v);
    // A conversion from s0, then (when it is under way) a switch from it onto another path.
    for (const bool arcs_on : {false, true}) {
      prm.arc_turns = arcs_on;
      const BuildStatus st = build_hybrid(p, s0, lim, prm, tr);
      REQUIRE(st != BuildStatus::invalid_input);
      test::CheckOptions o = test::hybrid_build_options(p.knots.back(), st, prm, 100);
      std::string err = test::check_trajectory(tr, lim, o);
      turning[arcs_on] += turns_in_place(tr) > 0;
      if (arcs_on) {
        ++builds;
        for (const Segment& s : tr.segments()) arcs += s.type == SegmentType::arc;
      }
      cur = tr;
      const double t_from = s0.t + 0.5, t_to = s0.t + 1.5;
      const Vec2 from = cur.state_at(t_to).position();
      Path q = random_path(rng, from, 4);
      double t_switch = 0.0;
      const BuildStatus sw = build_transition(cur, t_from, t_to, 20, q, lim, prm, tr, t_switch);
      if (sw == BuildStatus::ok || sw == BuildStatus::stop_at_knot) {
        o.goal = tr.knots().back();
        o.nonholonomic_strict = false;
        err += test::check_trajectory(tr, lim, o);
        if (arcs_on && turns_in_place(tr) > 0) err += " switch turns in place;";
      }
      if (!err.empty()) {
        ++failures;
        FAIL_CHECK("case " << i << " arc_turns " << arcs_on << " status " << to_string(st) << ":" << err);
      }
    }
  }
  CHECK(failures == 0);
  // Without arcs most conversions turn in place somewhere (sharp random knots, headings facing
  // away); with them none should: an arc reaches every knot but one at the robot itself.
  WARN("skip_tight_knots " << prm.skip_tight_knots << ": conversions turning in place " << turning[0] << " -> "
                           << turning[1] << " of " << builds << ", arcs " << arcs);
  CHECK(turning[0] > builds / 5);
  CHECK(turning[1] == 0);
  CHECK(arcs > builds / 5);
}
