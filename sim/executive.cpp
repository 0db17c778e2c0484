#include "sim/executive.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <thread>

#include "sim/obstacle_script.hpp"
#include "sim/odometry.hpp"
#include "sim/planner_lock.hpp"
#include "sim/planning_loop.hpp"
#include "sim/run_metrics.hpp"
#include "sim/trace_hash.hpp"
#include "sim/world.hpp"

namespace ramp::sim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTimeEps = 1e-9;  ///< cycle times are due within this of a step [s]

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

planner::Planner make_planner(const Scenario& sc) {
  const planner::RobotModel model{sc.robot.shape.footprint(), sc.robot.limits, sc.robot.wheel_base};
  planner::Task task;
  task.region = Vec2(sc.world.size[0], sc.world.size[1]);
  task.region_margin = sc.world.walls ? 0.0 : sc.world.margin;
  task.goal = sc.robot.goal;
  task.has_goal_theta = sc.robot.has_goal_theta;
  task.goal_theta = sc.robot.goal_theta;
  task.goal_tolerance = sc.robot.goal_tolerance;
  return planner::Planner(sc.planner, model, task, sc.seed);
}

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall0 = Clock::now();
  RunResult result;
  RunSummary& sum = result.summary;
  Recording& rec = result.recording;
  sum.scenario = sc.name;
  sum.seed = sc.seed;
  sum.mode = planner::to_string(sc.planner.mode);

  World world(sc);
  const int n = world.body_count();
  std::vector<ObstacleScript> scripts;
  scripts.reserve(sc.obstacles.size());
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i) scripts.emplace_back(sc.obstacles[i], sc.seed, i);
  Odometry odometry(sc.robot.start, sc.robot.motion_error.odometry, Rng::stream(sc.seed, 2));

  planner::Planner planner = make_planner(sc);

  for (int i = 0; i < n; ++i) {
    rec.names.push_back(world.name(i));
    rec.footprints.push_back(world.footprint(i));
    rec.is_static.push_back(world.is_static(i));
  }
  const double dt = world.dt();
  rec.frames.reserve(static_cast<std::size_t>(sc.duration / dt) + 2);

  TraceHash hash;
  RunMetrics metrics;
  std::vector<double> planning_ms;
  std::vector<Twist> commands(n);
  std::vector<planner::ObstacleObservation> observations;

  auto record_frame = [&](double t, const Twist& cmd, bool paused) {
    Frame f;
    f.t = t;
    f.bodies.reserve(n);
    for (int i = 0; i < n; ++i) {
      f.bodies.push_back(world.kinematics(i));
      hash.add(f.bodies.back().pose.x);
      hash.add(f.bodies.back().pose.y);
      hash.add(f.bodies.back().pose.theta);
    }
    f.odometry = odometry.state();
    f.command = cmd;
    f.paused = paused;
    rec.frames.push_back(std::move(f));
  };
  auto observe = [&](double t) {
    observations.clear();
    for (int i = 1; i < n; ++i) {
      const BodyKinematics k = world.kinematics(i);
      planner::ObstacleObservation o;
      o.id = i - 1;
      o.state.t = t;
      o.state.pose = k.pose;
      o.state.v = k.v;
      o.state.w = k.w;
      o.footprint = world.footprint(i);
      observations.push_back(std::move(o));
    }
    return observations;
  };

  // Realtime mode: planning cycles back to back in their own thread, everything else here.
  PlannerLock planner_lock;
  std::atomic<double> sim_now{0.0};
  auto lock = [&]() {
    return opt.realtime ? std::unique_lock<PlannerLock>(planner_lock) : std::unique_lock<PlannerLock>();
  };

  // t = 0: the first sensing cycle, then the planner starts from the robot's odometry.
  record_frame(0.0, Twist{}, false);
  metrics.min_clearance = world.robot_clearance();
  {
    auto g = lock();
    planner.sense(0.0, observe(0.0));
    planner.start(0.0, odometry.state());
  }
  long sense_n = 1, plan_n = 0;
  const double sense_period = 1.0 / sc.planner.cycles.sensing_hz;
  const double plan_period = 1.0 / sc.planner.cycles.planning_hz;

  PlanningLoop planning_loop(
      planner, planner_lock, [&] { return sim_now.load(); }, [&] { return odometry.state(); });
  if (opt.realtime) planning_loop.start();

  std::int64_t control_seen = 0, switches_seen = 0;
  bool was_paused = false;
  const bool record_snapshots = opt.record_planner;
  std::string outcome = "timeout";

  while (true) {
    const double t = world.time();
    bool planner_changed = false;
    Twist cmd;
    bool paused = false;
    {
      auto g = lock();
      if (t >= sense_n * sense_period - kTimeEps) {
        planner.sense(t, observe(t));
        ++sense_n;
        planner_changed = true;
      }
      if (!opt.realtime && t >= plan_n * plan_period - kTimeEps) {
        const auto c0 = Clock::now();
        planner.plan(t, odometry.state());
        planning_ms.push_back(seconds_since(c0) * 1e3);
        ++plan_n;
        planner_changed = true;
      }
      if (t >= planner.next_control_time() - kTimeEps) {
        planner.control(t, odometry.state());
        planner_changed = true;
      }
      cmd = planner.command(t, odometry.state());
      paused = planner.paused();
      const auto& st = planner.stats();
      for (; control_seen < st.control_cycles; ++control_seen)
        rec.events.push_back({Event::Kind::control_cycle, t, ""});
      for (; switches_seen < st.trajectory_switches; ++switches_seen)
        rec.events.push_back({Event::Kind::trajectory_switch, t, ""});
      if (record_snapshots && (planner_changed || rec.snapshots.empty())) {
        planner::Snapshot s;
        planner.snapshot(s);
        s.t = t;
        rec.snapshots.push_back(std::move(s));
      }
    }
    if (paused != was_paused) rec.events.push_back({paused ? Event::Kind::pause : Event::Kind::resume, t, ""});
    was_paused = paused;

    commands[0] = cmd;
    for (int i = 1; i < n; ++i) commands[i] = scripts[i - 1].command(t, world.kinematics(i).pose);

    const BodyKinematics before = world.kinematics(0);
    world.step(commands);
    const BodyKinematics after = world.kinematics(0);
    const double t1 = world.time();
    {
      auto g = lock();
      odometry.update(before.pose, after.pose, after.v, after.w, t1, dt);
    }
    sim_now.store(t1);
    metrics.add(before, after, dt, world.in_contact(0), paused);
    metrics.min_clearance = std::min(metrics.min_clearance, world.robot_clearance());
    record_frame(t1, cmd, paused);

    for (const Contact& c : world.robot_contacts()) {
      if (sum.collisions == 0) sum.first_collision_with = c.name;
      ++sum.collisions;
      rec.events.push_back({Event::Kind::collision, c.t, c.name});
    }

    if (opt.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(t1));
    const double dg = std::hypot(after.pose.x - sc.robot.goal.x(), after.pose.y - sc.robot.goal.y());
    if (dg <= sc.robot.goal_tolerance) {
      outcome = "goal";
      sum.time_to_goal = t1;
      rec.events.push_back({Event::Kind::goal, t1, ""});
      break;
    }
    if (sum.collisions > 0 && sc.sim.stop_on_collision) {
      outcome = "collision";
      break;
    }
    if (t1 >= sc.duration - kTimeEps || (opt.on_step && !opt.on_step(t1))) {
      rec.events.push_back({Event::Kind::timeout, t1, ""});
      break;
    }
  }
  if (opt.realtime) {
    planning_loop.stop();
    planning_ms = planning_loop.cycle_ms();
  }
  if (sum.collisions > 0 && outcome == "timeout") outcome = "collision";

  const auto& st = planner.stats();
  sum.outcome = outcome;
  sum.sim_time = world.time();
  sum.physics_steps = world.steps();
  sum.planning_cycles = st.planning_cycles;
  sum.control_cycles = st.control_cycles;
  sum.sensing_cycles = st.sensing_cycles;
  sum.trajectory_switches = st.trajectory_switches;
  metrics.to_summary(sum);
  sum.planning_cycle_ms = moments(planning_ms);
  sum.control_cycle_s = moments(st.control_cycle_lengths);
  sum.trace_hash = hash.hex();
  sum.wall_time = seconds_since(wall0);
  sum.realtime_factor = sum.wall_time > 0.0 ? sum.sim_time / sum.wall_time : 0.0;
  return result;
}

}  // namespace ramp::sim
