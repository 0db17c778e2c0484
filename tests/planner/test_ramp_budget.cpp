// RAMP-H's planning budget: counted in lockstep runs (children_per_cycle), and in real-time
// runs a time budget per planning cycle (modify.time_budget_ms) on the clock it is given.

#include <catch2/catch.hpp>

#include "planner/planner_params.hpp"
#include "planner/ramp/ramp_planner.hpp"

using namespace ramp;
using namespace ramp::planner;

namespace {

/// Children made over `cycles` planning cycles from the paper's start pose.
double children_made(const PlannerParams& params, std::function<double()> clock, int cycles) {
  RampPlanner p(params, RobotModel{}, Task{}, 7, true, std::move(clock));
  BodyState s;
  s.pose = Pose{0.0, 0.0, 0.785398};
  REQUIRE(p.start(0.0, s) == Status::ok);
  for (int i = 1; i <= cycles; ++i) REQUIRE(p.plan(0.05 * i, s) != Status::invalid_input);
  std::vector<ReportField> out;
  p.report(out);
  REQUIRE(out.size() == 1);
  REQUIRE(out[0].key == "children_made");
  return out[0].number;
}

}  // namespace

TEST_CASE("a time budget buys more children only where a clock is given", "[planner][budget]") {
  PlannerParams params;
  params.modify.children_per_cycle = 4;
  const int cycles = 20;
  const double counted = children_made(params, {}, cycles);
  CHECK(counted > 0);
  CHECK(counted <= 4.0 * cycles);

  params.modify.time_budget_ms = 1.0;
  // Lockstep (no clock): the budget is ignored, the run is the same.
  CHECK(children_made(params, {}, cycles) == counted);
  // A clock that advances 10 us per reading: about 100 children fit in each 1 ms budget.
  double now = 0.0;
  const double timed = children_made(params, [&now] { return now += 1e-5; }, cycles);
  CHECK(timed > 20.0 * cycles);
  CHECK(timed <= (100.0 + 4.0 + 1.0) * cycles);  // the budget's readings, and the 4 counted first
  // Never fewer than children_per_cycle attempts: a budget already spent still makes them.
  double frozen = 0.0;
  const double late = children_made(params, [&frozen] { return frozen += 1.0; }, cycles);
  CHECK(late == counted);
}
