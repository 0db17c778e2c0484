#include "sim/obstacle_disruption.hpp"

#include <cmath>
#include <limits>

namespace ramp::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint64_t kHaltStream = 2000;      ///< + the obstacle's index (at most 1000 obstacles)
constexpr std::uint64_t kReversalStream = 3000;  ///< + the obstacle's index

/// Exponential waiting time of a Poisson process of `rate` [1/s].
double wait(Rng& rng, double rate) { return -std::log(1.0 - rng.uniform()) / rate; }
}  // namespace

ObstacleDisruption::Process::Process(const ObstacleFault& f, Rng r)
    : rate(f.rate), length(f.time), rng(r), start(kInf), end(kInf) {
  if (rate > 0.0) {
    start = wait(rng, rate);
    end = start + length;
  }
}

bool ObstacleDisruption::Process::active(double t) {
  while (t >= end) {  // the next event starts after this one ends
    start = end + wait(rng, rate);
    end = start + length;
  }
  return t >= start;
}

ObstacleDisruption::ObstacleDisruption(const HostileSpec& h, std::uint64_t seed, std::size_t index, bool is_static)
    : halts_(is_static ? ObstacleFault{0.0, 1.0} : h.halts, Rng::stream(seed, kHaltStream + index)),
      reversals_(is_static ? ObstacleFault{0.0, 1.0} : h.reversals, Rng::stream(seed, kReversalStream + index)) {}

ObstacleDisruption::State ObstacleDisruption::state(double t) {
  const bool halted = halts_.active(t);
  const bool reversing = reversals_.active(t);  // advanced either way: its events do not depend on halts
  if (halted) return State::halted;
  return reversing ? State::reversing : State::none;
}

Twist apply(ObstacleDisruption::State state, const Twist& script) {
  switch (state) {
    case ObstacleDisruption::State::none: return script;
    case ObstacleDisruption::State::halted: return Twist{};
    case ObstacleDisruption::State::reversing: return Twist{-script.v, -script.w};
  }
  return script;
}

}  // namespace ramp::sim
