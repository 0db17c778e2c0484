#include "bridge/sim_base.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "sim/plant.hpp"

namespace ramp::bridge {

namespace {
constexpr std::size_t kMaxLog = 100000;    ///< commands kept for commands()
}  // namespace

SimBaseParams SimBaseParams::from(const sim::Scenario& sc) {
  SimBaseParams p;
  p.odom_hz = sc.bridge.sim_odom_hz;
  p.command_timeout = sc.bridge.sim_command_timeout;
  return p;
}

SimBase::SimBase(const sim::Scenario& scenario, const SimBaseParams& params) : sc_(scenario), params_(params) {}

void SimBase::send(const Twist& cmd) {
  const double now = steady_seconds();
  std::lock_guard<std::mutex> l(m_);
  command_ = cmd;
  command_at_ = now;
  if (log_.size() == kMaxLog) log_.erase(log_.begin(), log_.begin() + kMaxLog / 2);
  log_.emplace_back(now, cmd);
}

OdometrySample SimBase::robot() const {
  std::lock_guard<std::mutex> l(m_);
  return robot_;
}

void SimBase::obstacles(std::vector<ObstacleSample>& out) const {
  std::lock_guard<std::mutex> l(m_);
  out = obstacles_;
}

std::vector<std::pair<double, Twist>> SimBase::commands() const {
  std::lock_guard<std::mutex> l(m_);
  return log_;
}

bool SimBase::started() const {
  std::lock_guard<std::mutex> l(m_);
  return command_at_ >= 0.0;
}

sim::RunSummary SimBase::run(StopFlag& stop, const OnPublish& on_publish) {
  sim::Plant plant(sc_);
  const sim::World& world = plant.world();
  std::uint64_t seq = 0;
  std::vector<ObstacleSample> published;
  std::vector<planner::ObstacleObservation> sensed;
  const auto publish = [&] {
    const double now = steady_seconds();
    OdometrySample r;
    r.state = plant.odometry();
    r.state.t = now;
    r.received = now;
    r.seq = ++seq;
    // The obstacles' states as the scenario's hostile conditions deliver them: a lost cycle
    // publishes none; old ones are stamped as old.
    published.clear();
    const bool delivered = plant.sense(sensed);
    for (std::size_t i = 0; delivered && i < sensed.size(); ++i) {
      const planner::ObstacleObservation& s = sensed[i];
      if (world.is_static(s.id + 1)) continue;
      ObstacleSample o;
      o.index = s.id;
      o.state = s.state;
      o.state.t = now - (plant.time() - s.state.t);
      o.received = now;
      published.push_back(o);
    }
    {
      std::lock_guard<std::mutex> l(m_);
      robot_ = r;
      if (delivered) obstacles_ = published;
    }
    if (on_publish) on_publish(r, published);
  };

  // t = 0: publish and, if asked, hold the world until the first command.
  const double pub_period = 1.0 / params_.odom_hz;
  publish();
  while (params_.wait_for_command && !started() && !stop.requested()) {
    stop.wait_until(steady_seconds() + pub_period);
    publish();
  }

  const long steps_per_pub = std::max(1L, std::lround(1.0 / (params_.odom_hz * plant.dt())));
  sim::Outcome outcome = sim::Outcome::timeout;
  const double wall0 = steady_seconds();
  while (!stop.requested()) {
    Twist cmd;
    {
      std::lock_guard<std::mutex> l(m_);
      const double age = steady_seconds() - command_at_;
      const bool fresh = command_at_ >= 0.0 && (params_.command_timeout <= 0.0 || age <= params_.command_timeout);
      cmd = fresh ? command_ : Twist{};
    }
    plant.step(cmd);
    if (world.steps() % steps_per_pub == 0) publish();
    if (const std::optional<sim::Outcome> end = plant.ended()) {
      outcome = *end;
      break;
    }
    stop.wait_until(wall0 + plant.time());  // pace: sim time runs with the wall clock
  }
  publish();  // the final state

  sim::RunSummary sum;
  plant.summarize(plant.final_outcome(outcome), sum);
  sum.wall_time = steady_seconds() - wall0;
  sum.realtime_factor = sum.wall_time > 0.0 ? sum.sim_time / sum.wall_time : 0.0;
  return sum;
}

}  // namespace ramp::bridge
