#include "sim/plant.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::sim {

namespace {
constexpr double kTimeEps = 1e-9;  ///< [s]

std::vector<bool> static_flags(const Scenario& sc) {
  std::vector<bool> out;
  for (const ObstacleSpec& o : sc.obstacles) out.push_back(o.is_static);
  return out;
}
}  // namespace

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::goal: return "goal";
    case Outcome::collision: return "collision";
    case Outcome::timeout: return "timeout";
    case Outcome::fault: return "fault";
    case Outcome::stopped_short: return "stopped_short";
  }
  return "?";
}

Plant::Plant(const Scenario& sc, const PlantOptions& opt)
    : sc_(sc),
      world_(sc, opt),
      disruption_states_(sc.obstacles.size(), ObstacleDisruption::State::none),
      sensor_(sc.hostile, sc.seed, static_flags(sc)),
      odometry_(sc.robot.start, opt.motion_error ? sc.robot.motion_error.odometry : MotionError{}.odometry,
                Rng::stream(sc.seed, 2)),
      commands_(world_.body_count()) {
  scripts_.reserve(sc.obstacles.size());
  disruptions_.reserve(sc.obstacles.size());
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
    scripts_.emplace_back(sc.obstacles[i], sc.seed, i);
    disruptions_.emplace_back(sc.hostile, sc.seed, i, sc.obstacles[i].is_static);
  }
  metrics_.v_max = sc.robot.limits.v;
  hash_poses();
  metrics_.min_clearance = world_.robot_clearance();
  record_for_sensor();
}

void Plant::record_for_sensor() {
  if (!sensor_.records()) return;
  std::vector<BodyState> states;
  states.reserve(world_.body_count() - 1);
  for (int i = 1; i < world_.body_count(); ++i) {
    const BodyKinematics k = world_.kinematics(i);
    states.push_back(BodyState{world_.time(), k.pose, k.v, k.w});
  }
  sensor_.record(world_.time(), std::move(states));
}

void Plant::hash_poses() {
  for (int i = 0; i < world_.body_count(); ++i) {
    const Pose p = world_.kinematics(i).pose;
    hash_.add(p.x);
    hash_.add(p.y);
    hash_.add(p.theta);
  }
}

void Plant::observe(std::vector<planner::ObstacleObservation>& out) const {
  out.clear();
  for (int i = 1; i < world_.body_count(); ++i) {
    const BodyKinematics k = world_.kinematics(i);
    planner::ObstacleObservation o;
    o.id = i - 1;
    o.state.t = world_.time();
    o.state.pose = k.pose;
    o.state.v = k.v;
    o.state.w = k.w;
    o.footprint = world_.footprint(i);
    out.push_back(std::move(o));
  }
}

bool Plant::sense(std::vector<planner::ObstacleObservation>& out) {
  observe(broadcast_);
  return sensor_.sense(world_.time(), broadcast_, out);
}

void Plant::step(const Twist& robot_command, bool paused) {
  const double t = world_.time();
  commands_[0] = robot_command;
  for (int i = 1; i < world_.body_count(); ++i) {
    const Twist script = scripts_[i - 1].command(t, world_.kinematics(i).pose);
    disruption_states_[i - 1] = disruptions_[i - 1].state(t);
    commands_[i] = apply(disruption_states_[i - 1], script);
  }
  const BodyKinematics before = world_.kinematics(0);
  world_.step(commands_);
  const BodyKinematics after = world_.kinematics(0);
  const double t1 = world_.time();
  odometry_.update(before.pose, after.pose, after.v, after.w, t1, world_.dt());
  const OdometryJump& jump = sc_.hostile.odometry_jump;
  if (!odometry_jumped_ && t1 >= jump.at - kTimeEps) {
    odometry_.jump(Pose{jump.dx, jump.dy, jump.dtheta});
    odometry_jumped_ = true;
  }
  record_for_sensor();
  metrics_.add(before, after, world_.dt(), world_.in_contact(0), paused);
  metrics_.min_clearance = std::min(metrics_.min_clearance, world_.robot_clearance());
  hash_poses();
  for (const Contact& c : world_.robot_contacts()) {
    if (collisions_ == 0) first_collision_with_ = c.name;
    ++collisions_;
  }
  if (!goal_at_ && std::hypot(after.pose.x - sc_.robot.goal.x(), after.pose.y - sc_.robot.goal.y()) <=
                       sc_.robot.goal_tolerance)
    goal_at_ = t1;
}

std::optional<Outcome> Plant::ended() const {
  if (goal_at_) return Outcome::goal;
  if (collisions_ > 0 && sc_.sim.stop_on_collision) return Outcome::collision;
  if (world_.time() >= sc_.duration - kTimeEps) return Outcome::timeout;
  return std::nullopt;
}

Outcome Plant::final_outcome(Outcome reason) const {
  return reason == Outcome::timeout && collisions_ > 0 ? Outcome::collision : reason;
}

void Plant::summarize(Outcome outcome, RunSummary& s) const {
  s.scenario = sc_.name;
  s.seed = sc_.seed;
  s.mode = sc_.planner.mode;
  s.outcome = to_string(outcome);
  if (outcome == Outcome::goal) s.time_to_goal = goal_at_;
  s.sim_time = world_.time();
  s.physics_steps = world_.steps();
  s.collisions = collisions_;
  const Pose p = world_.kinematics(0).pose;
  s.goal_error = std::hypot(p.x - sc_.robot.goal.x(), p.y - sc_.robot.goal.y());
  s.first_collision_with = first_collision_with_;
  metrics_.to_summary(s);
  s.trace_hash = hash_.hex();
}

}  // namespace ramp::sim
