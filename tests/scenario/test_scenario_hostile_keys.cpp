// The `hostile:` section: every condition off by default, every key read, each range-checked
// with FILE:LINE:COLUMN, --set reaches them, the writer writes them back.

#include <cmath>

#include "sim/scenario/scenario_writer.hpp"
#include "test_scenario_helpers.hpp"

using namespace ramp;
using namespace ramp::sim;
using namespace ramp::sim::test;

TEST_CASE("hostile conditions are all off by default", "[scenario][hostile]") {
  const Scenario s = loads(kMinimal);
  const HostileSpec& h = s.hostile;
  CHECK(h.dropout == 0.0);
  CHECK(h.latency == 0.0);
  CHECK(h.noise.position == 0.0);
  CHECK(h.noise.heading == 0.0);
  CHECK(h.noise.speed == 0.0);
  CHECK(h.noise.turn_rate == 0.0);
  CHECK(h.halts.rate == 0.0);
  CHECK(h.reversals.rate == 0.0);
  CHECK(std::isinf(h.odometry_jump.at));
  CHECK(h.odometry_jump.dx == 0.0);
  CHECK(h.odometry_jump.dy == 0.0);
  CHECK(h.odometry_jump.dtheta == 0.0);
  // An empty block is its default too.
  const Scenario e = loads(kMinimal + "hostile:\n");
  CHECK(e.hostile.dropout == 0.0);
  CHECK(std::isinf(e.hostile.odometry_jump.at));
}

TEST_CASE("every hostile key is read", "[scenario][hostile]") {
  const Scenario s = loads(kMinimal +
                           "hostile:\n"
                           "  dropout: 0.25\n"
                           "  latency: 0.3\n"
                           "  noise: {position: 0.05, heading: 0.1, speed: 0.02, turn_rate: 0.2}\n"
                           "  halts: {rate: 0.1, time: 2.5}\n"
                           "  reversals: {rate: 0.2, time: 1.5}\n"
                           "  odometry_jump: {at: 7.5, dx: 0.3, dy: -0.2, dtheta: 0.4}\n");
  const HostileSpec& h = s.hostile;
  CHECK(h.dropout == 0.25);
  CHECK(h.latency == 0.3);
  CHECK(h.noise.position == 0.05);
  CHECK(h.noise.heading == 0.1);
  CHECK(h.noise.speed == 0.02);
  CHECK(h.noise.turn_rate == 0.2);
  CHECK(h.halts.rate == 0.1);
  CHECK(h.halts.time == 2.5);
  CHECK(h.reversals.rate == 0.2);
  CHECK(h.reversals.time == 1.5);
  CHECK(h.odometry_jump.at == 7.5);
  CHECK(h.odometry_jump.dx == 0.3);
  CHECK(h.odometry_jump.dy == -0.2);
  CHECK(h.odometry_jump.dtheta == 0.4);
  CHECK(std::isinf(loads(kMinimal + "hostile: {odometry_jump: {at: forever, dx: 1}}\n").hostile.odometry_jump.at));

  // --set reaches them, and the writer writes what differs from the defaults back.
  const Scenario o = loads(kMinimal, {"hostile.dropout=1", "hostile.halts.rate=0.5", "hostile.odometry_jump.at=3"});
  CHECK(o.hostile.dropout == 1.0);
  CHECK(o.hostile.halts.rate == 0.5);
  CHECK(o.hostile.odometry_jump.at == 3.0);
  const std::string text = scenario_yaml(s);
  INFO(text);
  CHECK(text.find("hostile: {dropout: 0.25, latency: 0.3,") != std::string::npos);
  const Scenario back = loads(text);
  CHECK(scenario_yaml(back) == text);
  CHECK(back.hostile.odometry_jump.dtheta == 0.4);
  CHECK(scenario_yaml(loads(kMinimal)).find("hostile") == std::string::npos);  // off: not written
}

TEST_CASE("hostile keys out of range are refused with FILE:LINE:COLUMN", "[scenario][hostile][errors]") {
  const std::string h = kMinimal + "hostile:\n";
  CHECK_ERROR(only_error(h + "  dropout: 1.5\n"), "t.yaml", 5, 12, "hostile.dropout: must be between 0 and 1, got 1.5");
  CHECK_ERROR(only_error(h + "  dropout: -0.1\n"), "t.yaml", 5, 12, "hostile.dropout: must be between 0 and 1");
  CHECK_ERROR(only_error(h + "  latency: -0.1\n"), "t.yaml", 5, 12, "hostile.latency: must be between 0 and 5, got -0.1");
  CHECK_ERROR(only_error(h + "  latency: 6\n"), "t.yaml", 5, 12, "hostile.latency: must be between 0 and 5, got 6");
  CHECK_ERROR(only_error(h + "  latency: .inf\n"), "t.yaml", 5, 12, "hostile.latency: must be a finite number");
  CHECK_ERROR(only_error(h + "  noise: {position: -0.01}\n"), "t.yaml", 5, 21,
              "hostile.noise.position: must be between 0 and 1, got -0.01");
  CHECK_ERROR(only_error(h + "  noise: {heading: 4}\n"), "t.yaml", 5, 20, "hostile.noise.heading: must be between 0 and");
  CHECK_ERROR(only_error(h + "  noise: {speed: 2}\n"), "t.yaml", 5, 18, "hostile.noise.speed: must be between 0 and 1");
  CHECK_ERROR(only_error(h + "  noise: {turn_rate: -1}\n"), "t.yaml", 5, 22, "hostile.noise.turn_rate: must be between");
  CHECK_ERROR(only_error(h + "  noise: {x: 1}\n"), "t.yaml", 5, 11, "unknown key 'x'");
  CHECK_ERROR(only_error(h + "  halts: {rate: -1}\n"), "t.yaml", 5, 17, "hostile.halts.rate: must be between 0 and 10, got -1");
  CHECK_ERROR(only_error(h + "  halts: {rate: 0.1, time: 0}\n"), "t.yaml", 5, 28,
              "hostile.halts.time: must be between 0.01 and 3600, got 0");
  CHECK_ERROR(only_error(h + "  reversals: {time: -2}\n"), "t.yaml", 5, 21, "hostile.reversals.time: must be between");
  CHECK_ERROR(only_error(h + "  odometry_jump: {at: 0}\n"), "t.yaml", 5, 23, "hostile.odometry_jump.at: must be > 0, got 0");
  CHECK_ERROR(only_error(h + "  odometry_jump: {at: soon}\n"), "t.yaml", 5, 23,
              "hostile.odometry_jump.at: expected a time in seconds or 'forever'");
  CHECK_ERROR(only_error(h + "  odometry_jump: {dx: 11}\n"), "t.yaml", 5, 23,
              "hostile.odometry_jump.dx: must be between -10 and 10, got 11");
  CHECK_ERROR(only_error(h + "  odometry_jump: {dtheta: 4}\n"), "t.yaml", 5, 27, "hostile.odometry_jump.dtheta: must be between");
  CHECK_ERROR(only_error(h + "  dropuot: 0.1\n"), "t.yaml", 5, 3, "unknown key 'dropuot'");
  CHECK_ERROR(only_error(kMinimal + "hostile: 3\n"), "t.yaml", 4, 10, "hostile");
  CHECK_ERROR(only_error(kMinimal, {"hostile.dropout=2"}), "--set", 1, 17, "hostile.dropout: must be between 0 and 1");
}
