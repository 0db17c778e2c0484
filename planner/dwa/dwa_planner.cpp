#include "planner/dwa/dwa_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/dwa/arc_rollout.hpp"
#include "planner/input_checks.hpp"

namespace ramp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kGridBeyondRegion = 1.0;  ///< the navigation grid's reach past an open region [m]
constexpr int kShownCandidates = 8;        ///< rollouts of the window drawn beside the chosen one
constexpr double kMinTurnError = 0.05;     ///< the fallback turns in place only beyond this error [rad]

/// Two lists of standing obstacles that a navigation function would treat alike.
bool same_standing(const std::vector<StandingObstacle>& a, const std::vector<StandingObstacle>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const Pose &p = a[i].pose, &q = b[i].pose;
    if (std::abs(p.x - q.x) > 0.01 || std::abs(p.y - q.y) > 0.01 || std::abs(wrap_angle(p.theta - q.theta)) > 0.05 ||
        a[i].footprint.radius != b[i].footprint.radius)
      return false;
  }
  return true;
}

/// The i-th of n samples of [lo, hi], both ends included; the middle when n == 1.
double sample(double lo, double hi, int i, int n) { return n == 1 ? 0.5 * (lo + hi) : lo + (hi - lo) * i / (n - 1); }

}  // namespace

DwaPlanner::DwaPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task)
    : p_(params.dwa), prediction_(params.prediction), collision_(params.collision), robot_(robot), task_(task) {
  query_.robot = &robot_.footprint;
  query_.margin = collision_.safety_margin;
  query_.margin_growth = collision_.margin_growth;
  query_.exact = collision_.exact_footprints;
  query_.goal = task_.goal;
  query_.goal_radius = task_.goal_tolerance;
  query_.clearance_cap = p_.dist_cap;  // dist scores clearances above it as it: the broad phase may skip them
  // As RAMP-H's, the centre keeps off walls and the world's edge.
  query_.keep_centre_in(
      centre_bounds(task_, robot_.footprint.radius, collision_.safety_margin, collision_.edge_clearance));
  const Vec2 reach(kGridBeyondRegion, kGridBeyondRegion);
  nav_lo_ = query_.lo.cwiseMax(-reach);
  nav_hi_ = query_.hi.cwiseMin(task_.region + reach);
  target_ = task_.goal;
}

Status DwaPlanner::start(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  started_ = true;
  t_ = t;
  odom_ = odometry;
  origin_ = odometry.pose;
  return Status::ok;
}

Status DwaPlanner::sense(double t, const std::vector<ObstacleObservation>& obstacles) {
  if (!std::isfinite(t) || !finite(obstacles)) return Status::invalid_input;
  ++stats_.sensing_cycles;
  t_ = t;
  obstacles_.clear();
  std::vector<StandingObstacle> standing;
  for (const ObstacleObservation& o : obstacles) {
    obstacles_.push_back({o.footprint, predict(o, prediction_, task_)});
    if (obstacles_.back().prediction.motion() == Prediction::Motion::standing)
      standing.push_back({o.footprint, o.state.pose});
  }
  if (!same_standing(standing, standing_)) {
    standing_ = std::move(standing);
    nav_stale_ = true;
  }
  return Status::ok;
}

Status DwaPlanner::plan(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  if (!started_) return Status::no_trajectory;
  ++stats_.planning_cycles;
  t_ = t;
  odom_ = odometry;
  if (at_goal_ || near_goal(odometry, task_)) {
    at_goal_ = true;
    chosen_ = {};
    return Status::goal_reached;
  }
  choose(t);
  return Status::ok;
}

Status DwaPlanner::control(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  return started_ ? Status::ok : Status::no_trajectory;
}

double DwaPlanner::next_control_time() const { return kInf; }

Twist DwaPlanner::command(double t, const BodyState& odometry) {
  if (!started_ || !finite(odometry)) return {};
  t_ = t;
  if (near_goal(odometry, task_)) at_goal_ = true;
  if (at_goal_) return {};
  return saturate_twist(chosen_, robot_.limits);
}

void DwaPlanner::update_navigation() {
  if (!p_.global_path || !nav_stale_) return;
  nav_stale_ = false;
  if (standing_.empty()) return;  // target() is not asked: the goal is in sight
  nav_.build(nav_lo_, nav_hi_, p_.grid_resolution, task_.goal, standing_, robot_.footprint.radius,
             collision_.safety_margin + p_.path_clearance, collision_.exact_footprints);
  ++navigation_builds_;
}

int DwaPlanner::steps() const {
  return std::max(1, static_cast<int>(std::ceil(p_.horizon / p_.rollout_dt - 1e-9)));
}

CollisionResult DwaPlanner::check(double t, const Twist& c) {
  rollout_arc(origin_, t, c, p_.rollout_dt, steps(), rollout_);
  const double t_end = rollout_.back().t;
  return check_collisions(SampleRange{rollout_.data(), rollout_.data() + rollout_.size()}, poses_, t_end, t_end,
                          obstacles_, query_);
}

double DwaPlanner::edge_gap() const {
  // from the first sample after the start: where the robot is now is the same for every pair
  double gap = kInf;
  for (std::size_t i = 1; i < rollout_.size(); ++i) {
    const TrajectoryState& s = rollout_[i];
    gap = std::min({gap, s.x - query_.lo.x(), s.y - query_.lo.y(), query_.hi.x() - s.x, query_.hi.y() - s.y});
  }
  return gap;
}

bool DwaPlanner::reaches_goal(double t_until) const {
  const double r2 = task_.goal_tolerance * task_.goal_tolerance;
  for (const TrajectoryState& s : rollout_)
    if (s.t <= t_until && (s.position() - task_.goal).squaredNorm() <= r2) return true;
  return false;
}

void DwaPlanner::choose(double t) {
  const Limits& lim = robot_.limits;
  // The window covers the time until the next choice, taken as the time since the last one.
  const double period = t_choice_ < 0.0 ? p_.control_period : std::max(p_.control_period, t - t_choice_);
  if (t_choice_ >= 0.0) stats_.control_cycle_lengths.push_back(t - t_choice_);
  ++stats_.control_cycles;
  t_choice_ = t;
  origin_ = odom_.pose;
  const Vec2 here = position(odom_);

  update_navigation();
  target_ = task_.goal;
  if (p_.global_path && !standing_.empty() && !nav_.target(here, target_)) target_ = task_.goal;

  // every rollout is sampled at the same times: each prediction evaluated once per time
  rollout_times(t, p_.rollout_dt, steps(), times_);
  poses_.fill(obstacles_, times_);
  window_ = dynamic_window({odom_.v, odom_.w}, lim, p_.v_min, period);
  nv_ = window_.v_hi > window_.v_lo ? p_.v_samples : 1;
  nw_ = window_.w_hi > window_.w_lo ? p_.w_samples : 1;
  grid_.resize(static_cast<std::size_t>(nv_) * nw_);
  const double v_floor = std::clamp(p_.v_min, -lim.v, lim.v);
  const double v_goal = std::sqrt(2.0 * lim.a * (here - task_.goal).norm());  // can stop at the goal
  const double t_heading = std::max(p_.heading_time, period);
  for (int i = 0; i < nv_; ++i) {
    for (int j = 0; j < nw_; ++j) {
      WindowCandidate& k = grid_[static_cast<std::size_t>(i) * nw_ + j];
      k.c = {sample(window_.v_lo, window_.v_hi, i, nv_), sample(window_.w_lo, window_.w_hi, j, nw_)};
      const CollisionResult r = check(t, k.c);
      k.clear = std::isinf(r.time);
      // Time left to brake in: to the last sample before the first collision (+inf: none on
      // the arc), less the period the robot drives at c before it can brake.
      const double braking = std::max(0.0, r.time - t - p_.rollout_dt - period);
      k.admissible = admissible(k.c, std::abs(k.c.v) * braking, std::abs(k.c.w) * braking, lim) &&
                     std::abs(k.c.v) <= v_goal;
      // An arc into the goal region before heading_time has nothing left to turn toward.
      const Pose h = braking_pose(arc_pose(origin_, k.c, t_heading), k.c, lim);
      const double angle = std::abs(wrap_angle(std::atan2(target_.y() - h.y, target_.x() - h.x) - h.theta));
      k.heading = reaches_goal(t + t_heading) ? 1.0 : 1.0 - angle / kPi;
      k.dist = std::clamp(p_.edges_in_dist ? std::min(r.clearance, edge_gap()) : r.clearance, 0.0, p_.dist_cap);
      k.velocity = (k.c.v - v_floor) / (lim.v - v_floor);
    }
  }
  best_ = score_window(grid_, nv_, nw_, {p_.heading_weight, p_.clearance_weight, p_.velocity_weight, p_.smoothing},
                       scratch_);
  if (best_ >= 0) {
    chosen_ = grid_[static_cast<std::size_t>(best_)].c;
    chosen_clear_ = grid_[static_cast<std::size_t>(best_)].clear;
    return;
  }
  // Nothing admissible: turn in place toward the target if the window allows it and that is
  // clear, else brake as hard as the window allows.
  ++fallback_cycles_;
  const Twist brake{std::clamp(0.0, window_.v_lo, window_.v_hi), std::clamp(0.0, window_.w_lo, window_.w_hi)};
  chosen_ = brake;
  chosen_clear_ = false;
  const double err = wrap_angle(std::atan2(target_.y() - here.y(), target_.x() - here.x()) - odom_.pose.theta);
  if (brake.v == 0.0 && std::abs(err) > kMinTurnError) {
    const Twist turn{0.0, std::clamp(std::copysign(lim.w, err), window_.w_lo, window_.w_hi)};
    if (turn.w != 0.0 && std::isinf(check(t, turn).time)) {
      chosen_ = turn;
      chosen_clear_ = true;
    }
  }
}

ActivityReport DwaPlanner::activity(double /*t*/) const {
  ActivityReport r;
  if (at_goal_) {
    r.activity = Activity::at_goal;
    return r;
  }
  if (t_choice_ < 0.0) return r;
  r.judged_clear = chosen_clear_;
  if (chosen_.v == 0.0 && chosen_.w != 0.0) r.activity = Activity::turning;
  else if (best_ < 0) r.activity = Activity::paused;
  else r.activity = Activity::following;
  return r;
}

void DwaPlanner::view(const Twist& c, std::uint64_t id, TrajectoryView& out) const {
  std::vector<TrajectoryState> samples;
  rollout_arc(origin_, t_choice_, c, p_.rollout_dt, steps(), samples);
  for (const TrajectoryState& s : samples) out.points.push_back(s.position());
  out.id = id;
}

void DwaPlanner::snapshot(Snapshot& out) const {
  out = Snapshot{};
  out.t = t_;
  for (const PredictedObstacle& o : obstacles_)
    out.predictions.push_back(predicted_centres(o.prediction, out.t, prediction_.horizon, 0.2));
  if (t_choice_ < 0.0 || at_goal_) return;
  const int n = static_cast<int>(grid_.size());
  const int shown = std::min(kShownCandidates, n);
  for (int s = 0; s < shown; ++s) {
    const int k = shown == 1 ? 0 : s * (n - 1) / (shown - 1);
    if (k == best_) continue;
    const WindowCandidate& c = grid_[static_cast<std::size_t>(k)];
    TrajectoryView v;
    view(c.c, static_cast<std::uint64_t>(k) + 1, v);
    v.feasible = c.admissible;
    v.cost = -c.score;
    out.population.push_back(std::move(v));
  }
  TrajectoryView chosen;
  view(chosen_, static_cast<std::uint64_t>(n) + 1, chosen);
  chosen.knots = {target_};
  out.population.push_back(chosen);
  out.best = static_cast<int>(out.population.size()) - 1;
  out.executing = std::move(chosen);
}

void DwaPlanner::report(std::vector<ReportField>& out) const {
  out.push_back({"dwa_fallback_cycles", static_cast<double>(fallback_cycles_), "", false});
  out.push_back({"dwa_navigation_builds", static_cast<double>(navigation_builds_), "", false});
}

}  // namespace ramp::planner
