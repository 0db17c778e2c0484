// Holonomic, hybrid and transition trajectories: hand-checked cases and seeded random properties
// (continuity at every joint, limits, Eq. 1, no stop or turn in place on the non-holonomic part,
// the transition search picks the latest feasible step).

#include <catch2/catch.hpp>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

#include "planner/rng.hpp"
#include "planner/trajectory_builder.hpp"
#include "trajectory_checks.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

using test::random_path;
using test::state;

std::string describe(const Path& p, const TrajectoryState& s) {
  std::ostringstream o;
  o << std::setprecision(17) << "start t=" << s.t << " (" << s.x << "," << s.y << ") theta=" << s.theta
    << " v=" << s.v << " w=" << s.w << " knots:";
  for (const Vec2& k : p.knots) o << " (" << k.x() << "," << k.y() << ")";
  return o.str();
}

int count(const Trajectory& t, SegmentType type) {
  int n = 0;
  for (const Segment& s : t.segments()) n += s.type == type;
  return n;
}

const Segment* first_of(const Trajectory& t, SegmentType type, double after = -INFINITY) {
  for (const Segment& s : t.segments())
    if (s.type == type && s.t_begin >= after) return &s;
  return nullptr;
}

}  // namespace

TEST_CASE("trajectory: holonomic baseline stops and turns, straights from rest to rest", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory tr;
  SECTION("square path from rest, facing away") {
    const Path p{{{0.0, 0.0}, {1.0, 0.0}, {1.0, 1.0}, {0.0, 1.0}}};
    REQUIRE(build_holonomic(p, state(5.0, 0.0, 0.0, kPi), lim, prm, tr) == BuildStatus::ok);
    const auto& s = tr.segments();
    REQUIRE(s.size() == 6);
    for (int i = 0; i < 6; ++i) CHECK(s[i].type == (i % 2 == 0 ? SegmentType::rotate : SegmentType::straight));
    CHECK(tr.start_time() == 5.0);
    CHECK(tr.nonholonomic_end_time() == 5.0);
    CHECK(tr.heading_change() == Approx(kPi));
    // Straight of 1 m, rest to rest, at v 0.33, a 1: 1/0.33 + 0.33 s.
    CHECK(s[1].duration() == Approx(1.0 / 0.33 + 0.33));
    CHECK(tr.end_state().position().isApprox(Vec2(0.0, 1.0)));
    test::CheckOptions o;
    o.check_goal = true;
    o.goal = {0.0, 1.0};
    o.nonholonomic_strict = false;
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
  SECTION("moving start brakes along the heading first") {
    const Path p{{{0.0, 0.0}, {0.0, 2.0}}};
    REQUIRE(build_holonomic(p, state(0.0, 0.0, 0.0, 0.0, 0.3), lim, prm, tr) == BuildStatus::ok);
    const Segment& b = tr.segments().front();
    CHECK(b.type == SegmentType::straight);
    CHECK(b.duration() == Approx(0.3));
    CHECK(b.state_at(b.t_end).x == Approx(0.045));  // v^2 / 2a
    CHECK(tr.segments()[1].type == SegmentType::rotate);
    CHECK(tr.end_state().position().isApprox(Vec2(0.0, 2.0)));
  }
}

TEST_CASE("trajectory: state_at is exact, clamped, samples at dt from the start", "[trajectory]") {
  const Limits lim;
  TrajectoryParams prm;
  prm.dt = 0.25;
  Trajectory tr;
  const Path p{{{1.0, 1.0}, {2.5, 1.0}, {2.5, 2.5}}};
  REQUIRE(build_hybrid(p, state(10.0, 1.0, 1.0, 0.0), lim, prm, tr) == BuildStatus::ok);
  CHECK(tr.state_at(-5.0).t == 10.0);
  CHECK(tr.state_at(-5.0).position() == Vec2(1.0, 1.0));
  CHECK(tr.state_at(1e9).position().isApprox(Vec2(2.5, 2.5)));
  CHECK(tr.state_at(1e9).v == Approx(0.0).margin(1e-12));
  const auto& sm = tr.samples();
  for (std::size_t i = 0; i + 1 < sm.size(); ++i) CHECK(sm[i].t == Approx(10.0 + 0.25 * i));
  CHECK(sm.back().t == tr.end_time());
  const SampleRange r = tr.samples_between(11.0, 12.0);
  CHECK(r.size() == 5);
  CHECK(r.begin()->t == Approx(11.0));
  for (const TrajectoryState& s : r) CHECK((s.t >= 11.0 && s.t <= 12.0));
  CHECK(tr.samples_between(100.0, 200.0).empty());
}

TEST_CASE("trajectory: translate shifts every position, nothing else", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory tr;
  const Path p{{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}, {0.5, 2.5}}};
  REQUIRE(build_hybrid(p, state(3.0, 0.5, 0.5, kPi / 2, 0.2), lim, prm, tr) == BuildStatus::ok);
  const Trajectory before = tr;
  const Vec2 d(0.1, -0.25);
  tr.translate(d);
  for (double t = 2.0; t < tr.end_time() + 1.0; t += 0.037) {
    const TrajectoryState a = before.state_at(t), b = tr.state_at(t);
    REQUIRE((b.position() - a.position() - d).norm() < 1e-12);
    REQUIRE(b.theta == a.theta);
    REQUIRE(b.v == a.v);
    REQUIRE(b.w == a.w);
  }
  REQUIRE(tr.samples().size() == before.samples().size());
  CHECK(tr.knots().front() == p.knots.front() + d);
  CHECK(tr.nonholonomic_end_time() == before.nonholonomic_end_time());
  test::CheckOptions o;
  CHECK(test::check_trajectory(tr, lim, o).empty());
}

namespace {
bool same_state(const TrajectoryState& a, const TrajectoryState& b) {
  return a.t == b.t && a.x == b.x && a.y == b.y && a.theta == b.theta && a.v == b.v && a.w == b.w && a.a == b.a &&
         a.alpha == b.alpha;
}
}  // namespace

TEST_CASE("trajectory: samples taken as asked for are those of sampling it whole, through copies and translations",
          "[trajectory]") {
  const Limits lim;
  TrajectoryParams prm;
  Rng rng(1220);
  for (int run = 0; run < 300; ++run) {
    INFO("run " << run);
    prm.dt = rng.uniform(0.02, 0.3);
    const Vec2 start(rng.uniform(0.0, 4.0), rng.uniform(0.0, 4.0));
    Trajectory lazy;
    const TrajectoryState s0 = state(rng.uniform(0.0, 50.0), start.x(), start.y(), rng.uniform(-kPi, kPi),
                                     rng.uniform(0.0, 0.3));
    if (build_hybrid(random_path(rng, start), s0, lim, prm, lazy) == BuildStatus::invalid_input) continue;
    Trajectory whole = lazy;
    const std::vector<TrajectoryState> all = whole.samples();
    REQUIRE(!all.empty());
    // Ranges at random times, in any order, against the whole sampling.
    const TrajectoryState* first = nullptr;
    std::size_t first_index = 0;
    for (int k = 0; k < 4; ++k) {
      const double t_a = rng.uniform(lazy.start_time() - 1.0, lazy.end_time() + 1.0);
      const double t_b = t_a + rng.uniform(0.0, 0.5 * lazy.duration());
      const SampleRange r = lazy.samples_between(t_a, t_b), w = whole.samples_between(t_a, t_b);
      REQUIRE(r.size() == w.size());
      for (std::size_t i = 0; i < r.size(); ++i) REQUIRE(same_state(r.begin()[i], w.begin()[i]));
      const std::size_t lo = lazy.first_sample_at(t_a);
      if (first == nullptr && !r.empty()) first = r.begin(), first_index = lo;
      const std::size_t n = rng.below(40);
      const SampleRange u = lazy.samples_up_to(lo, n, t_b);
      REQUIRE(u.size() == std::min<std::size_t>(n, w.size()));
      for (std::size_t i = 0; i < u.size(); ++i) REQUIRE(same_state(u.begin()[i], w.begin()[i]));
      // Copy part-way, translate the copy and the whole one: the same samples after.
      const Vec2 d(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
      Trajectory part = lazy, done = whole;
      part.translate(d);
      done.translate(d);
      REQUIRE(part.samples().size() == done.samples().size());
      for (std::size_t i = 0; i < done.samples().size(); ++i) REQUIRE(same_state(part.samples()[i], done.samples()[i]));
    }
    // Taking more samples moved none of those taken before.
    REQUIRE(lazy.samples().size() == all.size());
    if (first != nullptr) REQUIRE(first == lazy.samples().data() + first_index);
  }
}

TEST_CASE("trajectory: hybrid corner with the paper's limits", "[trajectory]") {
  const Limits lim;  // v 0.33, w pi/4, a 1, alpha pi/2, min radius 0.21
  TrajectoryParams prm;
  prm.slow_curves = false;  // the paper's test: the curve must allow w <= w_max at full speed
  Trajectory tr;
  const Path p{{{0.0, 0.0}, {1.5, 0.0}, {1.5, 1.5}, {3.0, 1.5}}};
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::ok);
  const auto& s = tr.segments();
  REQUIRE(s.size() == 5);
  CHECK(s[0].type == SegmentType::straight);
  CHECK(s[1].type == SegmentType::bezier);
  CHECK(s[2].type == SegmentType::straight);
  CHECK(s[3].type == SegmentType::rotate);  // the holonomic remainder turns at K2
  CHECK(s[4].type == SegmentType::straight);
  // lambda 0.70 (see the Bezier test): X0 0.45 m before the knot.
  CHECK(s[1].curve.x0.isApprox(Vec2(1.05, 0.0)));
  CHECK(s[1].curve.x1 == Vec2(1.5, 0.0));
  // Entered at the curve's full speed (|B'(0)| u'_max = v_max for equal legs).
  CHECK(s[0].state_at(s[0].t_end).v == Approx(0.33));
  CHECK(s[1].state_at(s[1].t_begin).v == Approx(0.33));
  CHECK(tr.nonholonomic_end_time() == s[1].t_end);
  CHECK(s[2].state_at(s[2].t_end).position().isApprox(Vec2(1.5, 1.5)));
  CHECK(tr.knots().size() == 4);

  // Slow curves (the default): a tighter curve (X0 closer to the knot), entered slower, and
  // still within w_max along it.
  prm.slow_curves = true;
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::ok);
  const Segment& c = tr.segments()[1];
  REQUIRE(c.type == SegmentType::bezier);
  CHECK(c.curve.x0.x() > 1.05 + 1e-6);
  CHECK(c.state_at(c.t_begin).v < 0.33);
  for (double t = c.t_begin; t <= c.t_end; t += 0.01) CHECK(std::abs(c.state_at(t).w) <= lim.w * (1 + 1e-6));
  CHECK(test::check_trajectory(tr, lim, test::CheckOptions{}).empty());
  CHECK(tr.heading_change() == 0.0);
  test::CheckOptions o;
  o.check_goal = true;
  o.goal = {3.0, 1.5};
  CHECK(test::check_trajectory(tr, lim, o).empty());
  // Faster than the holonomic baseline of the same path.
  Trajectory h;
  REQUIRE(build_holonomic(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, h) == BuildStatus::ok);
  CHECK(tr.duration() < h.duration());
}

TEST_CASE("trajectory: curve_every_knot curves through every knot a corner fits", "[trajectory]") {
  const Limits lim;
  TrajectoryParams prm;
  prm.curve_every_knot = true;
  Trajectory tr, paper;
  const TrajectoryState s0 = state(0.0, 0.0, 0.0, 0.0);
  SECTION("a zigzag: a curve at K1 and at K2, no turn in place, faster than the paper's run") {
    const Path p{{{0.0, 0.0}, {1.5, 0.0}, {1.5, 1.5}, {3.0, 1.5}}};
    REQUIRE(build_hybrid(p, s0, lim, prm, tr) == BuildStatus::ok);
    CHECK(count(tr, SegmentType::bezier) == 2);
    CHECK(count(tr, SegmentType::rotate) == 0);
    CHECK(tr.nonholonomic_end_time() == tr.segments()[3].t_end);
    test::CheckOptions o;
    o.check_goal = true;
    o.goal = {3.0, 1.5};
    CHECK(test::check_trajectory(tr, lim, o).empty());  // no stop before the last curve's end either
    prm.curve_every_knot = false;
    REQUIRE(build_hybrid(p, s0, lim, prm, paper) == BuildStatus::ok);
    CHECK(count(paper, SegmentType::rotate) == 1);
    CHECK(tr.duration() < paper.duration() - 1.0);
    // The first corner is the paper's: the same curve.
    CHECK(tr.segments()[1].curve.x0 == paper.segments()[1].curve.x0);
  }
  SECTION("a hairpin at K2: the run ends at rest there and turns in place") {
    const Path p{{{0.0, 0.0}, {1.5, 0.0}, {1.5, 1.5}, {1.5, 0.2}, {3.0, 0.2}}};
    REQUIRE(build_hybrid(p, s0, lim, prm, tr) == BuildStatus::ok);
    CHECK(count(tr, SegmentType::bezier) == 1);
    const Segment* r = first_of(tr, SegmentType::rotate);
    REQUIRE(r != nullptr);
    CHECK(r->origin.isApprox(Vec2(1.5, 1.5)));
    CHECK(tr.state_at(r->t_begin).v == 0.0);
    test::CheckOptions o;
    o.check_goal = true;
    o.goal = {3.0, 0.2};
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
  SECTION("a transition onto a zigzag curves on through its knots") {
    const Path p{{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}, {4.5, 2.5}}};
    REQUIRE(build_hybrid(p, state(0.0, 0.5, 0.5, kPi / 2), lim, prm, tr) == BuildStatus::ok);
    CHECK(count(tr, SegmentType::bezier) == 3);
    CHECK(count(tr, SegmentType::rotate) == 0);
    test::CheckOptions o;
    o.check_goal = true;
    o.goal = {4.5, 2.5};
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
}

TEST_CASE("trajectory: hybrid transition when the heading does not match (Fig. 1c)", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory tr;
  const Path p{{{0.5, 0.5}, {2.5, 0.5}, {2.5, 2.5}}};
  SECTION("at rest, facing 90 degrees off: two curves, no turn in place") {
    REQUIRE(build_hybrid(p, state(0.0, 0.5, 0.5, kPi / 2), lim, prm, tr) == BuildStatus::ok);
    CHECK(count(tr, SegmentType::bezier) == 2);
    CHECK(count(tr, SegmentType::rotate) == 0);
    CHECK(tr.segments()[0].type == SegmentType::straight);
    CHECK(tr.segments()[0].theta0 == Approx(kPi / 2));  // along the robot's heading
    CHECK(tr.heading_change() == Approx(kPi / 2));
    test::CheckOptions o;
    o.check_goal = true;
    o.goal = {2.5, 2.5};
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
  SECTION("moving at full speed, 45 degrees off") {
    REQUIRE(build_hybrid(p, state(0.0, 0.5, 0.5, -kPi / 4, 0.33), lim, prm, tr) == BuildStatus::ok);
    CHECK(count(tr, SegmentType::bezier) == 2);
    CHECK(tr.start_state().v == 0.33);
    test::CheckOptions o;
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
  SECTION("facing away: no transition fits, so it turns in place first") {
    REQUIRE(build_hybrid(p, state(0.0, 0.5, 0.5, kPi), lim, prm, tr) == BuildStatus::rotate_at_start);
    CHECK(tr.segments()[0].type == SegmentType::rotate);
    CHECK(count(tr, SegmentType::bezier) == 1);
    test::CheckOptions o;
    o.nh_begin = tr.segments()[0].t_end;
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
  SECTION("facing away while moving: brakes, turns, then the corner") {
    REQUIRE(build_hybrid(p, state(0.0, 0.5, 0.5, kPi, 0.2), lim, prm, tr) == BuildStatus::rotate_at_start);
    CHECK(tr.segments()[0].type == SegmentType::straight);
    CHECK(tr.segments()[1].type == SegmentType::rotate);
    test::CheckOptions o;
    o.nh_begin = tr.segments()[1].t_end;
    CHECK(test::check_trajectory(tr, lim, o).empty());
  }
}

TEST_CASE("trajectory: sharp corner falls back to a stop and turn at K1", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory tr;
  const Path p{{{0.0, 0.0}, {2.0, 0.0}, {0.0, 0.2}}};  // nearly a hairpin
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::stop_at_knot);
  CHECK(count(tr, SegmentType::bezier) == 0);
  CHECK(tr.segments()[0].state_at(tr.segments()[0].t_end).position().isApprox(Vec2(2.0, 0.0)));
  CHECK(tr.segments()[1].type == SegmentType::rotate);
}

TEST_CASE("trajectory: invalid input leaves the output untouched", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory tr;
  const Path p{{{0.0, 0.0}, {1.0, 0.0}}};
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::ok);
  const double d = tr.duration();
  CHECK(build_hybrid(p, state(0.0, 0.5, 0.0, 0.0), lim, prm, tr) == BuildStatus::invalid_input);  // K0 elsewhere
  CHECK(build_hybrid(p, state(NAN, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::invalid_input);
  Limits bad = lim;
  bad.a = 0.0;
  CHECK(build_holonomic(p, state(0.0, 0.0, 0.0, 0.0), bad, prm, tr) == BuildStatus::invalid_input);
  CHECK(build_hybrid(Path{}, state(0.0, 0.0, 0.0, 0.0), lim, prm, tr) == BuildStatus::invalid_input);
  double ts = -1.0;
  CHECK(build_transition(tr, 0.0, 1.0, 5, p, lim, prm, tr, ts) == BuildStatus::invalid_input);  // out is current
  CHECK(tr.duration() == d);
  // At the goal already: a trajectory that just comes to rest.
  const Path here{{{0.0, 0.0}}};
  REQUIRE(build_hybrid(here, state(0.0, 0.0, 0.0, 0.0, 0.2), lim, prm, tr) == BuildStatus::ok);
  CHECK(tr.end_state().v == 0.0);
}

TEST_CASE("trajectory: random hybrid conversions", "[trajectory][random]") {
  const Limits lim;
  TrajectoryParams prm;
  prm.slow_curves = GENERATE(false, true);
  prm.curve_every_knot = GENERATE(false, true);
  Rng rng(31337);
  Trajectory tr;
  int n_ok = 0, n_rot = 0, n_stop = 0, n_two = 0, n_three = 0;  // three: curves and no turn at all
  int failures = 0;
  for (int i = 0; i < 3000 && failures < 10; ++i) {
    const Vec2 start(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, start);
    double theta = rng.uniform(-kPi, kPi);
    if (rng.below(3) == 0) theta = p.segment_heading(0);  // matched
    const double v = rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, lim.v);
    const double w = rng.below(4) == 0 ? rng.uniform(-lim.w, lim.w) : 0.0;
    const TrajectoryState s0 = state(rng.uniform(0.0, 100.0), start.x(), start.y(), theta, v, w);
    const BuildStatus st = build_hybrid(p, s0, lim, prm, tr);
    std::string err;
    if (st == BuildStatus::invalid_input || st == BuildStatus::no_switch) {
      err = std::string(" status ") + to_string(st);
    } else {
      n_ok += st == BuildStatus::ok;
      n_rot += st == BuildStatus::rotate_at_start;
      n_stop += st == BuildStatus::stop_at_knot;
      n_two += count(tr, SegmentType::bezier) == 2;
      err = test::check_trajectory(
          tr, lim,
          test::hybrid_build_options(p.knots.back(), st, prm, prm.curve_every_knot ? static_cast<int>(p.knots.size()) : 3));
      const TrajectoryState b = tr.start_state();
      if (b.position() != start || b.v != v || b.t != s0.t) err += " start state differs;";
      if (std::abs(wrap_angle(b.theta - theta)) > prm.heading_tolerance + 1e-12) err += " start heading differs;";
      if (st == BuildStatus::ok && !prm.curve_every_knot && count(tr, SegmentType::bezier) > 2)
        err += " more than two curves;";
      if (st == BuildStatus::ok && prm.curve_every_knot && count(tr, SegmentType::rotate) == 0 &&
          count(tr, SegmentType::bezier) >= 3)
        ++n_three;
    }
    if (!err.empty()) {
      ++failures;
      FAIL_CHECK("case " << i << " status " << to_string(st) << ": " << describe(p, s0) << ":" << err);
    }
  }
  CHECK(failures == 0);
  // Not vacuous. With the paper's limits a corner at full speed needs a radius of v/w = 0.42 m,
  // so random knots (sharp corners, headings facing away) often stop and turn instead.
  CHECK(n_ok > 1000);
  CHECK(n_two > 300);
  CHECK(n_rot > 0);
  CHECK(n_stop > 0);
  CHECK((n_three > 50) == prm.curve_every_knot);
  WARN("hybrid (slow_curves " << prm.slow_curves << ", curve_every_knot " << prm.curve_every_knot << "): ok "
                              << n_ok << ", rotate_at_start " << n_rot << ", stop_at_knot " << n_stop
                              << ", two curves " << n_two << ", three or more and no turn " << n_three);
}

TEST_CASE("trajectory: transition when the current trajectory is straight rounds the corner at K0'", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory cur, out;
  const Path p{{{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}}};
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, cur) == BuildStatus::ok);
  const double t_from = 1.0, t_to = 2.5;
  const Vec2 k0 = cur.state_at(t_to).position();
  REQUIRE(k0.x() < 2.0);  // still on the first straight
  const Path target{{k0, {2.0, 1.5}, {3.5, 3.0}}};
  double t_switch = -1.0;
  const int m = 5;
  REQUIRE(build_transition(cur, t_from, t_to, m, target, lim, prm, out, t_switch) == BuildStatus::ok);
  // Step m would start the curve at K0' itself (no room): the latest feasible is earlier.
  CHECK(t_switch < t_to);
  CHECK_FALSE(transition_step_feasible(cur, t_from, t_to, m, m, target, lim, prm));
  const Segment* cs = first_of(out, SegmentType::bezier, t_switch - 1e-12);
  REQUIRE(cs != nullptr);
  CHECK(cs->t_begin == t_switch);
  CHECK((cs->curve.x1 - k0).norm() < 1e-9);  // X1 = K0'
  CHECK(count(out, SegmentType::bezier) == 2);
  CHECK(out.start_time() == t_from);
  for (double t = t_from; t <= t_switch; t += 0.05) CHECK((out.state_at(t).position() - cur.state_at(t).position()).norm() < 1e-12);
  test::CheckOptions o;
  o.check_goal = true;
  o.goal = {3.5, 3.0};
  const std::string err = test::check_trajectory(out, lim, o);
  CHECK(err == "");
  CHECK(out.knots().front() == k0);
}

TEST_CASE("trajectory: transition onto the line already driven needs no curve", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory cur, out;
  const Path p{{{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}}};
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, cur) == BuildStatus::ok);
  const Vec2 k0 = cur.state_at(2.5).position();
  const Path target{{k0, {2.8, 0.0}, {2.8, 2.0}}};
  double t_switch = -1.0;
  REQUIRE(build_transition(cur, 1.0, 2.5, 5, target, lim, prm, out, t_switch) == BuildStatus::ok);
  CHECK(t_switch == 2.5);  // the latest step
  CHECK(count(out, SegmentType::bezier) == 1);  // only the target's C': current's corner is not reached
  test::CheckOptions o;
  CHECK(test::check_trajectory(out, lim, o).empty());
}

TEST_CASE("trajectory: a target behind the robot cannot be switched to", "[trajectory]") {
  const Limits lim;
  const TrajectoryParams prm;
  Trajectory cur, out;
  const Path p{{{0.0, 0.0}, {3.0, 0.0}, {3.0, 3.0}}};
  REQUIRE(build_hybrid(p, state(0.0, 0.0, 0.0, 0.0), lim, prm, cur) == BuildStatus::ok);
  const Vec2 k0 = cur.state_at(2.5).position();
  const Path target{{k0, {0.0, 0.1}, {0.0, 2.0}}};
  const Trajectory before = out;
  double t_switch = -1.0;
  CHECK(build_transition(cur, 1.0, 2.5, 5, target, lim, prm, out, t_switch) == BuildStatus::no_switch);
  CHECK(t_switch == -1.0);
  for (int k = 1; k <= 5; ++k) CHECK_FALSE(transition_step_feasible(cur, 1.0, 2.5, 5, k, target, lim, prm));
}

TEST_CASE("trajectory: random transitions pick the latest feasible step", "[trajectory][random]") {
  const Limits lim;
  TrajectoryParams prm;
  prm.slow_curves = GENERATE(false, true);
  prm.curve_every_knot = GENERATE(false, true);
  Rng rng(2718);
  Trajectory cur, out;
  int n_ok = 0, n_none = 0, n_stop = 0, n_earlier = 0;
  int failures = 0;
  for (int i = 0; i < 1500 && failures < 10; ++i) {
    const Vec2 start(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, start);
    double theta = rng.below(2) ? p.segment_heading(0) : rng.uniform(-kPi, kPi);
    const TrajectoryState s0 = state(rng.uniform(0.0, 10.0), start.x(), start.y(), theta,
                                     rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, lim.v));
    if (build_hybrid(p, s0, lim, prm, cur) != BuildStatus::ok) continue;
    // A control cycle starting within the current trajectory, 1.2 .. 1.6 s long (as the authors).
    const double t_from = s0.t + rng.uniform(0.0, 0.6) * cur.duration();
    const double t_to = t_from + rng.uniform(1.2, 1.6);
    const int m = 1 + static_cast<int>(rng.below(10));
    const Path target = random_path(rng, cur.state_at(t_to).position());
    double t_switch = -1.0;
    const BuildStatus st = build_transition(cur, t_from, t_to, m, target, lim, prm, out, t_switch);
    std::ostringstream err;
    err << std::setprecision(17);
    if (st == BuildStatus::no_switch) {
      ++n_none;
      for (int k = 1; k <= m; ++k)
        if (transition_step_feasible(cur, t_from, t_to, m, k, target, lim, prm)) err << " step " << k << " was feasible;";
    } else if (st == BuildStatus::ok || st == BuildStatus::stop_at_knot) {
      n_ok += st == BuildStatus::ok;
      n_stop += st == BuildStatus::stop_at_knot;
      // t_switch is step k; every later step infeasible, step k feasible.
      int k = -1;
      for (int j = 1; j <= m; ++j)
        if (std::abs(t_switch - (j == m ? t_to : t_from + j * (t_to - t_from) / m)) < 1e-12) k = j;
      if (k < 0) err << " t_switch " << t_switch << " is not a step;";
      n_earlier += k < m;
      for (int j = k + 1; j <= m && k > 0; ++j)
        if (transition_step_feasible(cur, t_from, t_to, m, j, target, lim, prm)) err << " later step " << j << " feasible;";
      if (k > 0 && !transition_step_feasible(cur, t_from, t_to, m, k, target, lim, prm)) err << " chosen step infeasible;";
      // out follows current up to the switch, then the checks of every trajectory.
      if (out.start_time() != t_from) err << " starts at " << out.start_time() << ";";
      for (int j = 0; j <= 10; ++j) {
        const double t = t_from + (t_switch - t_from) * j / 10;
        const TrajectoryState a = out.state_at(t), b = cur.state_at(t);
        if ((a.position() - b.position()).norm() > 1e-12 || std::abs(a.v - b.v) > 1e-12) err << " differs from current at " << t << ";";
      }
      test::CheckOptions o = test::hybrid_build_options(
          target.knots.back(), st, prm, prm.curve_every_knot ? static_cast<int>(p.knots.size() + target.knots.size()) : 3);
      o.nh_begin = t_switch;
      err << test::check_trajectory(out, lim, o);
      // The transition starts at the switch with current's state there.
      const TrajectoryState sw = cur.state_at(t_switch), so = out.state_at(t_switch + 1e-12);
      if ((sw.position() - so.position()).norm() > 1e-9 || std::abs(wrap_angle(sw.theta - so.theta)) > 1e-9)
        err << " switch state differs;";
    } else {
      err << " status " << to_string(st);
    }
    if (!err.str().empty()) {
      ++failures;
      FAIL_CHECK("case " << i << " status " << to_string(st) << " m=" << m << " t_from=" << std::setprecision(17)
                         << t_from << " t_to=" << t_to << ": current " << describe(p, s0) << "; target "
                         << describe(target, cur.state_at(t_to)) << ":" << err.str());
    }
  }
  CHECK(failures == 0);
  CHECK(n_ok + n_stop > 150);
  CHECK(n_earlier > 50);
  CHECK(n_none > 50);
  WARN("transition (slow_curves " << prm.slow_curves << "): ok " << n_ok << ", stop_at_knot " << n_stop
                                  << ", no_switch " << n_none << ", switched before the last step " << n_earlier);
}

TEST_CASE("trajectory: skip_tight_knots aims past a first knot no curve fits, changing nothing else", "[trajectory][random]") {
  const Limits lim;
  TrajectoryParams off;
  off.curve_every_knot = GENERATE(false, true);
  TrajectoryParams on = off;
  on.skip_tight_knots = true;
  Rng rng(31415);
  Trajectory cur, out_off, out_on;
  int n_skipped = 0, n_still_stop = 0, n_same = 0;
  int failures = 0;
  for (int i = 0; i < 3000 && failures < 10; ++i) {
    const Vec2 start(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, start);
    const TrajectoryState s0 = state(0.0, start.x(), start.y(), p.segment_heading(0), rng.uniform(0.0, lim.v));
    if (build_hybrid(p, s0, lim, off, cur) != BuildStatus::ok) continue;
    const double t_from = rng.uniform(0.0, 0.6) * cur.duration();
    const double t_to = t_from + rng.uniform(1.2, 1.6);
    // Targets whose K1' is close (0.05 .. 0.4 m): often too near for any corner.
    Path target = random_path(rng, cur.state_at(t_to).position());
    if (target.knots.size() >= 3) {
      const Vec2 d = target.knots[1] - target.knots[0];
      target.knots[1] = target.knots[0] + d / d.norm() * rng.uniform(0.05, 0.4);
    }
    double ts_off = -1.0, ts_on = -1.0;
    const BuildStatus st_off = build_transition(cur, t_from, t_to, 5, target, lim, off, out_off, ts_off);
    const BuildStatus st_on = build_transition(cur, t_from, t_to, 5, target, lim, on, out_on, ts_on);
    std::ostringstream err;
    err << std::setprecision(17);
    if (st_off == BuildStatus::ok || st_on == st_off) {
      // A first knot that takes a curve, or nothing feasible past it: as without skipping.
      ++(st_off == BuildStatus::ok ? n_same : n_still_stop);
      if (st_on != st_off) err << " status " << to_string(st_on) << " instead of " << to_string(st_off) << ";";
      else if (st_on != BuildStatus::no_switch &&
               (ts_on != ts_off || out_on.end_time() != out_off.end_time() || out_on.knots() != out_off.knots()))
        err << " a different trajectory;";
    } else if (st_on != BuildStatus::ok) {
      err << " status " << to_string(st_on) << " instead of " << to_string(st_off) << ";";
    } else {
      ++n_skipped;
      // Its knots: the target's without some after K0', the goal kept.
      const Knots& k = out_on.knots();
      if (k.size() >= target.knots.size() || k.front() != target.knots.front() || k.back() != target.knots.back())
        err << " knots not a shortened target;";
      std::size_t j = 0;
      for (const Vec2& x : target.knots) j += j < k.size() && x == k[j];
      if (j != k.size()) err << " knots not in the target's order;";
      if (ts_on < t_from || ts_on > t_to) err << " switch time " << ts_on << " outside the cycle;";
      test::CheckOptions o;
      o.check_goal = true;
      o.goal = target.knots.back();
      o.heading_jump = on.heading_tolerance + 1e-9;
      o.nonholonomic_strict = true;  // no stop, no turn in place until the run ends
      o.nh_begin = ts_on;
      if (on.curve_every_knot) o.max_curves = static_cast<int>(p.knots.size() + target.knots.size());
      err << test::check_trajectory(out_on, lim, o);
      const TrajectoryState sw = cur.state_at(ts_on), so = out_on.state_at(ts_on + 1e-12);
      if ((sw.position() - so.position()).norm() > 1e-9) err << " switch state differs;";
    }
    if (!err.str().empty()) {
      ++failures;
      FAIL_CHECK("case " << i << ": current " << describe(p, s0) << "; target " << describe(target, cur.state_at(t_to))
                         << ":" << err.str());
    }
  }
  CHECK(failures == 0);
  CHECK(n_skipped > 50);
  CHECK(n_same > 100);
  WARN("skip_tight_knots (curve_every_knot " << off.curve_every_knot << "): aimed past " << n_skipped
                                              << ", as without (no curve at K1') " << n_still_stop << ", unchanged (a curve at K1') " << n_same);
}

namespace {
/// Largest jump of the turn rate where two segments meet, over the joints that both segments
/// drive (not at a turn in place or a stop) [rad/s].
double largest_joint_dw(const Trajectory& tr) {
  double worst = 0.0;
  const auto& seg = tr.segments();
  for (std::size_t i = 1; i < seg.size(); ++i) {
    if (seg[i - 1].type == SegmentType::rotate || seg[i].type == SegmentType::rotate) continue;
    const TrajectoryState a = seg[i - 1].state_at(seg[i - 1].t_end), b = seg[i].state_at(seg[i].t_begin);
    if (std::abs(a.v) < 1e-6) continue;  // at rest: a holonomic joint
    worst = std::max(worst, std::abs(b.w - a.w));
  }
  return worst;
}
}  // namespace

TEST_CASE("trajectory: joint_dw caps the jump of the turn rate where pieces meet, and changes no path", "[trajectory][random]") {
  const Limits lim;
  TrajectoryParams prm, capped;
  prm.curve_every_knot = capped.curve_every_knot = true;
  prm.arc_turns = capped.arc_turns = GENERATE(false, true);
  capped.joint_dw = 0.4;
  Rng rng(2024);
  Trajectory a, b;
  int both = 0, jumps = 0, slower = 0, failures = 0;
  double worst = 0.0;
  for (int i = 0; i < 2000 && failures < 10; ++i) {
    const Vec2 start(rng.uniform(0.0, 3.5), rng.uniform(0.0, 3.5));
    const Path p = random_path(rng, start);
    const double theta = rng.below(2) == 0 ? p.segment_heading(0) : rng.uniform(-kPi, kPi);
    const double v = rng.below(3) == 0 ? 0.0 : rng.uniform(0.0, 0.1);  // slow enough to take any joint
    const TrajectoryState s0 = state(0.0, start.x(), start.y(), theta, v, 0.0);
    const BuildStatus sa = build_hybrid(p, s0, lim, prm, a);
    const BuildStatus sb = build_hybrid(p, s0, lim, capped, b);
    if (sa == BuildStatus::invalid_input || sa == BuildStatus::no_switch || sb == BuildStatus::invalid_input ||
        sb == BuildStatus::no_switch)
      continue;
    ++both;
    std::string err;
    err = test::check_trajectory(b, lim,
                                 test::hybrid_build_options(p.knots.back(), sb, capped, static_cast<int>(p.knots.size()) + 2));
    const double dw = largest_joint_dw(b);
    worst = std::max(worst, dw);
    if (dw > capped.joint_dw + 1e-6) err += " turn rate jumps by " + std::to_string(dw) + ";";
    jumps += largest_joint_dw(a) > capped.joint_dw + 1e-6;
    // Where both took the same pieces (the same curves: a capped run may also fit another), the
    // cap only slows the robot down.
    bool same = sa == sb && a.segments().size() == b.segments().size();
    for (std::size_t k = 0; same && k < a.segments().size(); ++k) {
      const Segment &x = a.segments()[k], &y = b.segments()[k];
      same = x.type == y.type && x.state_at(x.t_begin).position().isApprox(y.state_at(y.t_begin).position(), 1e-9) &&
             x.state_at(x.t_end).position().isApprox(y.state_at(y.t_end).position(), 1e-9);
    }
    if (same) {
      if (b.duration() < a.duration() - 1e-9) err += " faster with the cap;";
      slower += b.duration() > a.duration() + 1e-6;
    }
    if (!err.empty()) {
      ++failures;
      FAIL_CHECK("case " << i << ": " << describe(p, s0) << ":" << err);
    }
  }
  CHECK(failures == 0);
  // Not vacuous: without the cap the turn rate jumps by more in many runs, and the cap slows them.
  CHECK(both > 1000);
  CHECK(jumps > 200);
  CHECK(slower > 200);
  WARN("joint_dw (arc_turns " << prm.arc_turns << "): " << both << " built, " << jumps << " jump more without it, "
                              << slower << " slower with it, largest jump with it " << worst << " rad/s");
}
