// The shortest Dubins curve (planner/dubins_curve.hpp): hand-computed cases, and over many
// random pose pairs every curve ends at its goal pose, no shorter than the straight line.

#include <catch2/catch.hpp>

#include <cmath>

#include "planner/dubins_curve.hpp"
#include "planner/rng.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {
void check_reaches(const Pose& a, const Pose& b, double r) {
  const DubinsCurve c = shortest_dubins(a, b, r);
  const Pose e = dubins_pose(a, c, r, c.total());
  INFO("from " << a.x << " " << a.y << " " << a.theta << " to " << b.x << " " << b.y << " " << b.theta << ", word "
               << c.word << ", lengths " << c.length[0] << " " << c.length[1] << " " << c.length[2]);
  CHECK(std::hypot(e.x - b.x, e.y - b.y) < 1e-7);
  CHECK(std::abs(wrap_angle(e.theta - b.theta)) < 1e-7);
  CHECK(c.total() >= std::hypot(b.x - a.x, b.y - a.y) - 1e-9);
  for (double l : c.length) CHECK(l >= 0.0);
  CHECK(c.length[0] <= 2 * kPi * r + 1e-9);
  CHECK(c.length[2] <= 2 * kPi * r + 1e-9);
}
}  // namespace

TEST_CASE("dubins: straight ahead, a half turn, the same pose", "[planner][dubins]") {
  const double r = 0.42;
  const DubinsCurve s = shortest_dubins({0, 0, 0}, {2, 0, 0}, r);
  CHECK(s.total() == Approx(2.0));
  CHECK(s.length[1] == Approx(2.0));
  CHECK(s.turn[1] == 0);
  // A left half circle to the pose one diameter to the left, facing back: pi r.
  const DubinsCurve u = shortest_dubins({0, 0, 0}, {0, 2 * r, kPi}, r);
  CHECK(u.total() == Approx(kPi * r));
  const Pose um = dubins_pose({0, 0, 0}, u, r, 0.5 * u.total());  // a quarter turn on: (r, r)
  CHECK(um.x == Approx(r));
  CHECK(um.y == Approx(r));
  // The same to the right (the word may be a tie, e.g. LRL with arcs of 1e-9 around the R).
  const DubinsCurve v = shortest_dubins({1, 1, kPi / 2}, {1 + 2 * r, 1, -kPi / 2}, r);
  CHECK(v.total() == Approx(kPi * r));
  const Pose vm = dubins_pose({1, 1, kPi / 2}, v, r, 0.5 * v.total());
  CHECK(vm.x == Approx(1 + r));
  CHECK(vm.y == Approx(1 + r));
  CHECK(shortest_dubins({1, 2, 0.3}, {1, 2, 0.3}, r).total() == 0.0);
  // A quarter turn left then 1 m straight: LS (the last arc of length 0).
  const DubinsCurve q = shortest_dubins({0, 0, 0}, {r, r + 1.0, kPi / 2}, r);
  CHECK(q.total() == Approx(kPi / 2 * r + 1.0));
}

TEST_CASE("dubins: random pose pairs, and a pair on which OMPL 1.5.2's own code aborts", "[planner][dubins]") {
  Rng rng(5);
  for (int i = 0; i < 5000; ++i) {
    const double r = rng.uniform(0.1, 1.0);
    const Pose a{rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-kPi, kPi)};
    // Far apart, close together, and almost the same pose.
    const double scale = i % 3 == 0 ? 4.0 : i % 3 == 1 ? 0.3 : 1e-4;
    const Pose b{a.x + scale * rng.uniform(-1, 1), a.y + scale * rng.uniform(-1, 1),
                 wrap_angle(a.theta + (i % 3 == 2 ? scale : kPi) * rng.uniform(-1, 1))};
    check_reaches(a, b, r);
  }
  check_reaches({3.6100471012326856, 0.63323137148061559, 2.9253310053729615},
                {1.3924397977436749, 0.32737148524713244, 0.35074020732823019}, 0.33 / 0.785398);
}
