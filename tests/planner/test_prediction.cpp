// Obstacle prediction (Sec. III-C3): one motion type per case, positions by hand.

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "planner/prediction.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {
BodyState sensed(double x, double y, double th, double v, double w, double t = 2.0) {
  BodyState s;
  s.t = t;
  s.pose = {x, y, th};
  s.v = v;
  s.w = w;
  return s;
}
}  // namespace

TEST_CASE("translation: straight along the heading at the sensed speed", "[prediction]") {
  const Prediction p(sensed(1, 2, kPi / 2, 0.3, 0.05), PredictionParams{});
  CHECK(p.motion() == Prediction::Motion::translation);
  const Pose q = p.at(4.0);  // 2 s later: 0.6 m up
  CHECK(q.x == Approx(1.0).margin(1e-12));
  CHECK(q.y == Approx(2.6));
  CHECK(q.theta == Approx(kPi / 2));
}

TEST_CASE("self-rotation keeps the position", "[prediction]") {
  const Prediction p(sensed(1, 2, 0, 0.0, 0.7), PredictionParams{});
  CHECK(p.motion() == Prediction::Motion::standing);
  const Pose q = p.at(3.0);
  CHECK(q.x == 1.0);
  CHECK(q.y == 2.0);
  CHECK(q.theta == Approx(0.7));
}

TEST_CASE("global rotation follows the arc of radius v / w", "[prediction]") {
  // v = 0.3, w = 0.6: radius 0.5, centre to the left of the heading (+x): (1, 2.5).
  const Prediction p(sensed(1, 2, 0, 0.3, 0.6), PredictionParams{});
  CHECK(p.motion() == Prediction::Motion::rotation);
  const double dt = kPi / 0.6;  // half a turn
  const Pose q = p.at(2.0 + dt);
  CHECK(q.x == Approx(1.0).margin(1e-9));
  CHECK(q.y == Approx(3.0));
  const Pose quarter = p.at(2.0 + dt / 2);
  CHECK(quarter.x == Approx(1.5));
  CHECK(quarter.y == Approx(2.5));
  CHECK(std::hypot(quarter.x - 1.0, quarter.y - 2.5) == Approx(0.5));
  CHECK(p.until() == Approx(2.0 + PredictionParams{}.horizon));
}

TEST_CASE("before the sensing time the sensed pose is returned", "[prediction]") {
  const Prediction p(sensed(1, 2, 0, 0.3, 0.0), PredictionParams{});
  const Pose q = p.at(1.0);
  CHECK(q.x == 1.0);
  CHECK(q.y == 2.0);
}

TEST_CASE("turn_time: on the arc for turn_time, then straight along the heading reached", "[prediction]") {
  // v = 0.3, w = 0.6 (radius 0.5, centre (1, 2.5)); a quarter turn takes pi / 1.2 s, after
  // which the obstacle heads +y from (1.5, 2.5).
  const double quarter = kPi / 1.2;
  PredictionParams prm;
  prm.turn_time = quarter;
  const Prediction p(sensed(1, 2, 0, 0.3, 0.6), prm);
  const Prediction arc(sensed(1, 2, 0, 0.3, 0.6), PredictionParams{});
  CHECK(p.motion() == Prediction::Motion::rotation);
  // Up to turn_time, the arc itself.
  for (const double dt : {0.0, 0.3, 1.0, quarter}) {
    const Pose a = p.at(2.0 + dt), b = arc.at(2.0 + dt);
    CHECK(a.x == Approx(b.x).margin(1e-12));
    CHECK(a.y == Approx(b.y).margin(1e-12));
    CHECK(a.theta == Approx(b.theta).margin(1e-12));
  }
  // Then 2 s straight up at 0.3 m/s: 0.6 m, the heading kept.
  const Pose q = p.at(2.0 + quarter + 2.0);
  CHECK(q.x == Approx(1.5));
  CHECK(q.y == Approx(3.1));
  CHECK(q.theta == Approx(kPi / 2));
  const Vec2 c = p.centre_at(2.0 + quarter + 2.0);
  CHECK(c.x() == q.x);
  CHECK(c.y() == q.y);
  // The predicted centre never moves faster than speed() (the broad phase's bound).
  for (double t = 2.0; t < 7.0; t += 0.05)
    CHECK((p.centre_at(t + 0.05) - p.centre_at(t)).norm() <= p.speed() * 0.05 + 1e-12);
  // A translation or a standing obstacle is not changed by it.
  const Prediction straight(sensed(1, 2, kPi / 2, 0.3, 0.05), prm);
  CHECK(straight.at(4.0).y == Approx(2.6));
  const Prediction standing(sensed(1, 2, 0, 0.0, 0.7), prm);
  CHECK(standing.at(5.0).x == 1.0);
}

TEST_CASE("edges: an obstacle driving into the world's edge is predicted to slide along it", "[prediction]") {
  // The paper's world: region 3.5 m square, edges 1 m outside it; an octagon of circumradius
  // 0.2 m (its flat sides 0.2 cos(pi/8) from its centre).
  Footprint octagon;
  octagon.radius = 0.2;
  for (int i = 0; i < 8; ++i)
    octagon.vertices.emplace_back(0.2 * std::cos(kPi / 8 + i * kPi / 4), 0.2 * std::sin(kPi / 8 + i * kPi / 4));
  const CentreBox box = centre_box(Vec2(3.5, 3.5), 1.0, octagon);
  const double inner = 0.2 * std::cos(kPi / 8);
  CHECK(box.lo.x() == Approx(-1.0 + inner));
  CHECK(box.hi.y() == Approx(4.5 - inner));
  Footprint disc;
  disc.circle = true;
  disc.radius = 0.3;
  CHECK(centre_box(Vec2(3.5, 3.5), 0.0, disc).hi.x() == Approx(3.2));  // walls on the border
  CHECK(std::isinf(centre_box(Vec2(3.5, 3.5), std::numeric_limits<double>::infinity(), disc).hi.x()));
  const CentreBox tight = centre_box(Vec2(0.4, 3.0), 0.0, disc);  // narrower than the body
  CHECK(tight.lo.x() == Approx(0.2));
  CHECK(tight.hi.x() == Approx(0.2));

  PredictionParams prm;
  prm.edges = true;
  // 0.1 m from the east edge, heading south-east at 0.3 m/s: it reaches the edge, then slides
  // south at the velocity's component along it.
  const double x0 = box.hi.x() - 0.1, c = std::cos(kPi / 4);
  const Prediction p(sensed(x0, 2.0, -kPi / 4, 0.3, 0.0), prm, box);
  const Prediction paper(sensed(x0, 2.0, -kPi / 4, 0.3, 0.0), PredictionParams{}, box);
  const double t_edge = 0.1 / (0.3 * c);
  CHECK(p.centre_at(2.0 + 0.5 * t_edge).isApprox(paper.centre_at(2.0 + 0.5 * t_edge)));
  const Vec2 later = p.centre_at(2.0 + 2.0);
  CHECK(later.x() == Approx(box.hi.x()));
  CHECK(later.y() == Approx(2.0 - 0.6 * c));
  CHECK(paper.centre_at(4.0).x() > box.hi.x() + 0.2);  // without edges: through the edge
  CHECK(p.at(4.0).theta == Approx(-kPi / 4));           // the heading is kept

  // A turning one too, and its centre still moves no faster than speed().
  const Prediction turning(sensed(3.9, 4.0, 0.5, 0.3, 0.7), prm, box);
  for (double t = 2.0; t < 7.0; t += 0.05) {
    const Vec2 a = turning.centre_at(t);
    CHECK(a.x() <= box.hi.x() + 1e-12);
    CHECK(a.y() <= box.hi.y() + 1e-12);
    CHECK((turning.centre_at(t + 0.05) - a).norm() <= turning.speed() * 0.05 + 1e-12);
  }
  // Off (the default), a box changes nothing.
  const Prediction off(sensed(x0, 2.0, -kPi / 4, 0.3, 0.0), PredictionParams{}, box);
  CHECK(off.centre_at(4.0).x() == paper.centre_at(4.0).x());
}
