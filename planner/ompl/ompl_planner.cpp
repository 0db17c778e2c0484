#include "planner/ompl/ompl_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "planner/collision_checker.hpp"
#include "planner/input_checks.hpp"
#include "planner/ompl/dubins_search.hpp"
#include "planner/tracking_controller.hpp"

namespace ramp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Margins, goal and where the centre may be, as RAMP-H has them, with the block's margins.
CollisionQuery make_query(const OmplParams& p, bool exact, const RobotModel& robot, const Task& task) {
  CollisionQuery q;
  q.robot = &robot.footprint;
  q.exact = exact;  // the collision block's exact_footprints, as RAMP-H and DWA
  q.margin = p.safety_margin;
  q.margin_growth = p.margin_growth;
  q.goal = task.goal;
  q.goal_radius = task.goal_tolerance;
  // The centre keeps off walls and the world's edge, as RAMP-H's and DWA's.
  q.keep_centre_in(centre_bounds(task, robot.footprint.radius, p.safety_margin, p.edge_clearance));
  return q;
}

}  // namespace

struct OmplPlanner::Impl {
  Impl(const PlannerParams& pp, const RobotModel& r, const Task& t, std::uint64_t seed, std::function<double()> c)
      : params(pp),
        p(pp.ompl),
        robot(r),
        task(t),
        clock(std::move(c)),
        query(make_query(pp.ompl, pp.collision.exact_footprints, robot, task)),
        search(pp.ompl, robot, task, query, pp.trajectory.dt, seed) {}

  PlannerParams params;
  OmplParams p;
  RobotModel robot;
  Task task;
  std::function<double()> clock;  ///< real-time runs only
  CollisionQuery query;           ///< points at robot.footprint
  DubinsSearch search;
  PlannerStats stats;

  bool started{false};
  bool at_goal{false};
  bool braking{false};  ///< stopped: the followed path collides soon, or there is none
  bool exec_clear{false};  ///< the followed path was clear at the last sensing cycle
  BodyState odom;
  std::vector<PredictedObstacle> obstacles;

  Trajectory exec;       ///< the path followed
  bool has_exec{false};
  Trajectory candidate;  ///< the latest path planned, taken at the next control cycle if `pending`
  std::vector<Vec2> waypoints;
  bool has_candidate{false};
  bool pending{false};
  double next_cc{kInf};
  double last_cc{-1.0};
  double next_replan{-kInf};
  bool replan_due{true};

  // Figures for summary.json.
  std::int64_t searches{0}, found{0}, taken{0}, no_path{0}, invalid_start{0}, rejected{0}, collision_replans{0},
      brakes{0}, iterations{0};

  /// First predicted collision of tr in [t, t + check_horizon] (standing obstacles along all of
  /// it); +inf if none.
  double first_hit(const Trajectory& tr, double t) const {
    return check_collisions(tr, t, t + p.check_horizon, tr.end_time(), obstacles, query).time;
  }

  /// Whether the candidate should replace what the robot does now.
  bool better(double t) const {
    const double hit = first_hit(candidate, t);
    if (braking || !has_exec) return hit > t + p.resume_time;
    if (hit <= t + p.brake_time) return false;
    const double hit_exec = first_hit(exec, t);
    if (hit > hit_exec) return true;
    return hit == kInf && hit_exec == kInf && candidate.end_time() < exec.end_time();
  }

  /// Plan from the robot's odometry at t within this cycle's budget: again while a path found
  /// collides and budget is left.
  void replan(double t) {
    TrajectoryState s = to_trajectory_state(odom);
    s.t = t;
    std::int64_t left = p.iterations;
    double deadline = 0.0;
    if (clock) deadline = clock() + p.time_limit;
    const std::function<bool()> spend = [&] { return clock ? clock() < deadline : left-- > 0; };
    next_replan = t + p.replan_period;
    replan_due = false;
    while (true) {
      SearchStats st;
      ++searches;
      const SearchStatus status = search.search(s, obstacles, spend, candidate, waypoints, st);
      iterations += st.iterations;
      if (status != SearchStatus::found) {
        ++(status == SearchStatus::invalid_start ? invalid_start : no_path);
        if (!has_exec) braking = true;  // nothing to follow: stand
        return;
      }
      ++found;
      has_candidate = true;
      if (better(t)) {
        pending = true;
        next_cc = t;
        return;
      }
      ++rejected;
      // A path that collides: try again with what is left; one that is merely slower: keep ours.
      if (std::isinf(first_hit(candidate, t)) || !(clock ? clock() < deadline : left > 0)) return;
    }
  }

  void take_candidate(double t) {
    ++stats.control_cycles;
    if (last_cc >= 0.0) stats.control_cycle_lengths.push_back(t - last_cc);
    last_cc = t;
    if (has_exec) ++stats.trajectory_switches;
    std::swap(exec, candidate);
    has_exec = true;
    has_candidate = false;
    pending = false;
    braking = false;
    exec_clear = std::isinf(first_hit(exec, t));
    ++taken;
  }
};

OmplPlanner::OmplPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task, std::uint64_t seed,
                         std::function<double()> clock)
    : impl_(std::make_unique<Impl>(params, robot, task, seed, std::move(clock))) {}
OmplPlanner::~OmplPlanner() = default;

Status OmplPlanner::start(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  m.started = true;
  m.odom = odometry;
  return Status::ok;
}

Status OmplPlanner::sense(double t, const std::vector<ObstacleObservation>& obstacles) {
  if (!std::isfinite(t) || !finite(obstacles)) return Status::invalid_input;
  Impl& m = *impl_;
  ++m.stats.sensing_cycles;
  m.obstacles.clear();
  for (const auto& o : obstacles) m.obstacles.push_back({o.footprint, predict(o, m.params.prediction, m.task)});
  if (!m.started || m.at_goal || !m.has_exec || m.braking) return m.braking ? Status::paused : Status::ok;
  const double hit = m.first_hit(m.exec, t);
  m.exec_clear = std::isinf(hit);
  if (hit <= t + m.p.brake_time) {
    m.braking = true;
    ++m.brakes;
  }
  if (std::isfinite(hit)) {
    if (!m.replan_due) ++m.collision_replans;
    m.replan_due = true;
  }
  return m.braking ? Status::paused : Status::ok;
}

Status OmplPlanner::plan(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  if (!m.started) return Status::no_trajectory;
  ++m.stats.planning_cycles;
  m.odom = odometry;
  if (m.at_goal || near_goal(odometry, m.task)) return Status::goal_reached;
  if (m.braking || !m.has_exec || m.replan_due || t >= m.next_replan) m.replan(t);
  return m.braking ? Status::paused : Status::ok;
}

Status OmplPlanner::control(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  if (!m.started) return Status::no_trajectory;
  m.odom = odometry;
  m.next_cc = kInf;
  if (m.pending && !m.at_goal) m.take_candidate(t);
  return m.braking ? Status::paused : Status::ok;
}

double OmplPlanner::next_control_time() const { return impl_->next_cc; }

Twist OmplPlanner::command(double t, const BodyState& odometry) {
  Impl& m = *impl_;
  if (!m.started || !finite(odometry)) return {};
  if (near_goal(odometry, m.task)) m.at_goal = true;
  if (m.at_goal || m.braking || !m.has_exec) return {};
  const TrajectoryState r = m.exec.state_at(t);
  return track({{r.x, r.y, r.theta}, r.v, r.w}, odometry.pose, m.robot.limits, m.params.tracking);
}

bool OmplPlanner::paused() const { return impl_->braking; }
bool OmplPlanner::goal_reached() const { return impl_->at_goal; }
const PlannerStats& OmplPlanner::stats() const { return impl_->stats; }

ActivityReport OmplPlanner::activity(double /*t*/) const {
  const Impl& m = *impl_;
  ActivityReport r;
  r.judged_clear = m.has_exec && m.exec_clear;
  if (m.at_goal) r.activity = Activity::at_goal;
  else if (m.braking) r.activity = Activity::paused;
  else r.activity = m.has_exec ? Activity::following : Activity::none;  // Dubins paths never turn in place
  return r;
}

void OmplPlanner::snapshot(Snapshot& out) const {
  const Impl& m = *impl_;
  out = Snapshot{};
  out.t = m.odom.t;
  out.paused = m.braking;
  const auto view = [&](const Trajectory& tr, TrajectoryView& v) {
    for (const TrajectoryState& s : tr.samples_between(out.t, tr.end_time())) v.points.push_back(s.position());
    v.knots = tr.knots();
  };
  if (m.has_candidate) {
    TrajectoryView v;
    view(m.candidate, v);
    v.feasible = m.pending;
    out.population.push_back(std::move(v));
  }
  if (m.has_exec) view(m.exec, out.executing);
  for (const PredictedObstacle& o : m.obstacles)
    out.predictions.push_back(predicted_centres(o.prediction, out.t, m.params.prediction.horizon, 0.2));
}

void OmplPlanner::report(std::vector<ReportField>& out) const {
  const Impl& m = *impl_;
  const auto number = [&](const char* key, double v) { out.push_back({key, v, "", false}); };
  number("ompl_turning_radius", m.search.turning_radius());
  number("ompl_searches", static_cast<double>(m.searches));
  number("ompl_paths_found", static_cast<double>(m.found));
  number("ompl_paths_taken", static_cast<double>(m.taken));
  number("ompl_paths_rejected", static_cast<double>(m.rejected));
  number("ompl_no_path", static_cast<double>(m.no_path));
  number("ompl_invalid_start", static_cast<double>(m.invalid_start));
  number("ompl_collision_replans", static_cast<double>(m.collision_replans));
  number("ompl_brakes", static_cast<double>(m.brakes));
  number("ompl_iterations", static_cast<double>(m.iterations));
}

}  // namespace ramp::planner
