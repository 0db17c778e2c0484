// Genetic operators: start and goal kept, knots inside the region and spaced, bounded.

#include <catch2/catch.hpp>

#include "planner/genetic_operators.hpp"

using namespace ramp;
using namespace ramp::planner;

TEST_CASE("every operator keeps start, goal, region and knot spacing", "[modify]") {
  // the paper's square, and a box of the kind a walled aisle gives (knots kept off the walls)
  const KnotBox region = GENERATE(KnotBox(Vec2(3.5, 3.5)), KnotBox(Vec2(0.27, 0.27), Vec2(5.73, 1.1)));
  const Vec2 start(0, 0), goal(3.5, 3.5);
  ModifyParams p;
  Rng rng(42);
  int changed[kOperatorCount] = {0, 0, 0, 0, 0};
  for (int c = 0; c < 20000; ++c) {
    Knots a = random_path(start, goal, region, p, rng);
    Knots b = random_path(start, goal, region, p, rng);
    REQUIRE(knots_valid(a, region, p.min_knot_spacing));
    const int interior = static_cast<int>(a.size()) - 2;
    CHECK(interior >= 0);
    CHECK(interior <= p.initial_knots_max);
    const Operator op = static_cast<Operator>(rng.below(kOperatorCount));
    Knots child = a;
    const bool ok = op == Operator::crossover ? crossover(a, b, child, region, p, rng) : apply(op, child, region, p, rng);
    INFO("operator " << to_string(op) << " case " << c);
    if (!ok) {
      if (op != Operator::crossover) CHECK(child == a);  // a failed operator changes nothing
      continue;
    }
    ++changed[static_cast<int>(op)];
    CHECK(child.front() == start);
    CHECK(child.back() == goal);
    CHECK(knots_valid(child, region, p.min_knot_spacing));
    for (std::size_t i = 1; i + 1 < child.size(); ++i) {
      CHECK(child[i].x() >= region.lo.x());
      CHECK(child[i].y() >= region.lo.y());
      CHECK(child[i].x() <= region.hi.x());
      CHECK(child[i].y() <= region.hi.y());
    }
    CHECK(static_cast<int>(child.size()) - 2 <= p.max_interior_knots);
    if (op == Operator::insert) CHECK(child.size() == a.size() + 1);
    if (op == Operator::remove) CHECK(child.size() + 1 == a.size());
    if (op == Operator::change || op == Operator::swap) CHECK(child.size() == a.size());
    if (op == Operator::swap) CHECK(child != a);
  }
  for (int i = 0; i < kOperatorCount; ++i) CHECK(changed[i] > 1000);
}

TEST_CASE("operators give up after a bounded number of draws", "[modify]") {
  // A region so small that no interior knot can be 0.33 m from both ends.
  const Vec2 region(0.3, 0.3);
  ModifyParams p;
  Rng rng(1);
  Knots k{Vec2(0, 0), Vec2(0.3, 0.3)};
  CHECK_FALSE(insert_knot(k, region, p, rng));
  CHECK(k.size() == 2);
  CHECK_FALSE(remove_knot(k, region, p, rng));
  CHECK_FALSE(change_knot(k, region, p, rng));
  CHECK_FALSE(swap_knots(k, region, p, rng));
  const Knots r = random_path(Vec2(0, 0), Vec2(0.3, 0.3), region, p, rng);
  CHECK(r.size() == 2);
}

TEST_CASE("crossover joins a head of one parent to a tail of the other", "[modify]") {
  const Vec2 region(10, 10);
  ModifyParams p;
  Rng rng(3);
  const Knots a{Vec2(0, 0), Vec2(1, 5), Vec2(2, 5), Vec2(10, 10)};
  const Knots b{Vec2(0, 0), Vec2(5, 1), Vec2(5, 2), Vec2(10, 10)};
  for (int i = 0; i < 200; ++i) {
    Knots child;
    if (!crossover(a, b, child, region, p, rng)) continue;
    // every knot comes from a (a prefix) then b (a suffix)
    std::size_t j = 0;
    while (j < child.size() && j < a.size() && child[j] == a[j]) ++j;
    for (std::size_t m = j; m < child.size(); ++m) {
      bool in_b = false;
      for (const auto& q : b) in_b = in_b || q == child[m];
      CHECK(in_b);
    }
  }
}
