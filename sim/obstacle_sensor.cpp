#include "sim/obstacle_sensor.hpp"

namespace ramp::sim {

namespace {
constexpr double kTimeEps = 1e-9;            ///< [s]
constexpr std::uint64_t kDropoutStream = 20;
constexpr std::uint64_t kNoiseStream = 21;
}  // namespace

ObstacleSensor::ObstacleSensor(const HostileSpec& h, std::uint64_t seed, std::vector<bool> is_static)
    : h_(h),
      is_static_(std::move(is_static)),
      latency_(h.latency),
      noisy_(h.noise.position > 0.0 || h.noise.heading > 0.0 || h.noise.speed > 0.0 || h.noise.turn_rate > 0.0),
      dropout_rng_(Rng::stream(seed, kDropoutStream)),
      noise_rng_(Rng::stream(seed, kNoiseStream)) {}

void ObstacleSensor::record(double t, std::vector<BodyState> states) {
  history_.emplace_back(t, std::move(states));
  // Keep one record at or before t - latency: the oldest any later cycle can ask for.
  while (history_.size() >= 2 && history_[1].first <= t - latency_ + kTimeEps) history_.pop_front();
}

bool ObstacleSensor::sense(double t, const std::vector<planner::ObstacleObservation>& now,
                           std::vector<planner::ObstacleObservation>& out) {
  const bool lost = h_.dropout > 0.0 && t > kTimeEps && dropout_rng_.uniform() < h_.dropout;
  std::vector<planner::ObstacleObservation> got = now;
  if (latency_ > 0.0 && !history_.empty()) {
    // The latest record at or before t - latency (the first one while t < latency).
    std::size_t k = 0;
    while (k + 1 < history_.size() && history_[k + 1].first <= t - latency_ + kTimeEps) ++k;
    const std::vector<BodyState>& old = history_[k].second;
    for (std::size_t i = 0; i < got.size() && i < old.size(); ++i) got[i].state = old[i];
  }
  if (noisy_) add_noise(got);  // drawn for lost cycles too: the noise's draws do not depend on dropouts
  if (lost) return false;
  out = std::move(got);
  return true;
}

void ObstacleSensor::add_noise(std::vector<planner::ObstacleObservation>& obs) {
  for (auto& o : obs) {
    if (o.id >= 0 && static_cast<std::size_t>(o.id) < is_static_.size() && is_static_[o.id]) continue;
    // Five draws per moving obstacle whatever is on, so one noise's draws do not depend on another's.
    const double nx = noise_rng_.normal(), ny = noise_rng_.normal(), nth = noise_rng_.normal(),
                 nv = noise_rng_.normal(), nw = noise_rng_.normal();
    o.state.pose.x += h_.noise.position * nx;
    o.state.pose.y += h_.noise.position * ny;
    o.state.pose.theta = wrap_angle(o.state.pose.theta + h_.noise.heading * nth);
    o.state.v += h_.noise.speed * nv;
    o.state.w += h_.noise.turn_rate * nw;
  }
}

}  // namespace ramp::sim
