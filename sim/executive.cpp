#include "sim/executive.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <string>
#include <thread>

#include "sim/failure_analysis.hpp"
#include "planner/registry.hpp"
#include "sim/plant.hpp"
#include "sim/planner_lock.hpp"
#include "sim/planner_setup.hpp"
#include "sim/planning_loop.hpp"

namespace ramp::sim {

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kTimeEps = 1e-9;  ///< cycle times are due within this of a step [s]

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// The first planner fault of a run, from whichever thread finds it.
class FaultLatch {
 public:
  /// Keep `st` of `cycle` at time t if it is a fault and none was kept; true if it is one.
  bool check(planner::Status st, const char* cycle, double t) {
    if (st != planner::Status::invalid_input) return false;
    char buf[96];
    std::snprintf(buf, sizeof buf, "%s at t = %.3f s: invalid_input", cycle, t);
    set(buf);
    return true;
  }
  void set(const std::string& what) {
    std::lock_guard<std::mutex> l(m_);
    if (what_.empty()) what_ = what;
    raised_.store(true);
  }
  bool raised() const { return raised_.load(); }
  std::string what() const {
    std::lock_guard<std::mutex> l(m_);
    return what_;
  }

 private:
  mutable std::mutex m_;
  std::string what_;
  std::atomic<bool> raised_{false};
};

}  // namespace

RunResult run_scenario(const Scenario& sc, const RunOptions& opt) {
  const auto wall0 = Clock::now();
  RunResult result;
  RunSummary& sum = result.summary;
  Recording& rec = result.recording;

  // A clairvoyant planner's run replays its plan: the robot's own motion error is off.
  const planner::PlannerEntry* entry = planner::find_planner(sc.planner.mode);
  const bool clairvoyant = entry && entry->clairvoyant;
  PlantOptions plant_options;
  plant_options.motion_error = !clairvoyant;
  Plant plant(sc, plant_options);
  const World& world = plant.world();
  const int n = plant.body_count();
  std::unique_ptr<planner::Planner> planner_ptr =
      make_planner(sc, opt.realtime ? std::function<double()>([wall0] { return seconds_since(wall0); })
                                    : std::function<double()>());
  planner::Planner& planner = *planner_ptr;

  for (int i = 0; i < n; ++i) {
    rec.names.push_back(world.name(i));
    rec.footprints.push_back(world.footprint(i));
    rec.is_static.push_back(world.is_static(i));
  }
  rec.frames.reserve(static_cast<std::size_t>(sc.duration / plant.dt()) + 2);

  std::vector<double> planning_ms;
  std::vector<planner::ObstacleObservation> observations;
  FaultLatch fault;

  auto record_frame = [&](double t, const Twist& cmd, bool paused) {
    Frame f;
    f.t = t;
    f.bodies.reserve(n);
    for (int i = 0; i < n; ++i) f.bodies.push_back(plant.kinematics(i));
    f.odometry = plant.odometry();
    f.command = cmd;
    f.paused = paused;
    rec.frames.push_back(std::move(f));
  };
  // A sensing cycle: what the planner receives of the obstacles (hostile conditions included);
  // a lost cycle (hostile.dropout) does not call the planner.
  auto sense = [&](double t, const char* cycle) {
    if (plant.sense(observations)) fault.check(planner.sense(t, observations), cycle, t);
  };
  FirstContact& contact = sum.first_contact;
  // The robot at rest [m/s, rad/s]: a planner that declared the goal has stopped.
  constexpr double kRestV = 0.01, kRestW = 0.01;

  // Realtime mode: planning cycles back to back in their own thread, everything else here; the
  // planning thread reads the odometry of the last step through `odometry`, under the lock.
  PlannerLock planner_lock;
  std::atomic<double> sim_now{0.0};
  BodyState odometry = plant.odometry();
  auto lock = [&]() {
    return opt.realtime ? std::unique_lock<PlannerLock>(planner_lock) : std::unique_lock<PlannerLock>();
  };

  // t = 0: the first sensing cycle, then the planner starts from the robot's odometry.
  record_frame(0.0, Twist{}, false);
  {
    auto g = lock();
    sense(0.0, "first sensing cycle");  // never lost
    if (!fault.raised()) {
      const auto c0 = Clock::now();
      fault.check(planner.start(0.0, odometry), "start", 0.0);
      sum.start_ms = seconds_since(c0) * 1e3;
    }
  }
  long sense_n = 1, plan_n = 0;
  const double sense_period = 1.0 / sc.planner.cycles.sensing_hz;
  const double plan_period = 1.0 / sc.planner.cycles.planning_hz;

  PlanningLoop planning_loop(
      planner, planner_lock, [&] { return sim_now.load(); }, [&] { return odometry; },
      [&](const std::string& what) { fault.set(what); });
  if (opt.realtime && !fault.raised()) planning_loop.start();

  std::int64_t control_seen = 0, switches_seen = 0;
  bool was_paused = false;
  bool goal_declared = false;
  const bool record_snapshots = opt.record_planner;
  Outcome outcome = Outcome::timeout;

  while (!fault.raised()) {
    const double t = plant.time();
    bool planner_changed = false;
    Twist cmd;
    bool paused = false;
    {
      auto g = lock();
      if (t >= sense_n * sense_period - kTimeEps) {
        sense(t, "sensing cycle");
        ++sense_n;
        planner_changed = true;
      }
      if (!opt.realtime && t >= plan_n * plan_period - kTimeEps) {
        const auto c0 = Clock::now();
        const planner::Status st = planner.plan(t, odometry);
        planning_ms.push_back(seconds_since(c0) * 1e3);
        fault.check(st, "planning cycle", t);
        ++plan_n;
        planner_changed = true;
      }
      if (t >= planner.next_control_time() - kTimeEps) {
        fault.check(planner.control(t, odometry), "control cycle", t);
        planner_changed = true;
      }
      cmd = planner.command(t, odometry);
      paused = planner.paused();
      goal_declared = planner.goal_reached();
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
    if (fault.raised()) break;
    if (paused != was_paused) rec.events.push_back({paused ? Event::Kind::pause : Event::Kind::resume, t, ""});
    was_paused = paused;

    plant.step(cmd, paused);
    const double t1 = plant.time();
    {
      auto g = lock();
      odometry = plant.odometry();
    }
    sim_now.store(t1);
    record_frame(t1, cmd, paused);
    for (const Contact& c : plant.new_contacts()) {
      rec.events.push_back({Event::Kind::collision, c.t, c.name});
      if (contact.happened) continue;
      auto g = lock();
      contact = analyse_contact(c, rec.frames[rec.frames.size() - 2].bodies, rec.frames.back().bodies,
                                planner.activity(t), observations, sc.planner.prediction, task_of(sc));
    }

    if (opt.realtime) std::this_thread::sleep_until(wall0 + std::chrono::duration<double>(t1));
    if (const std::optional<Outcome> end = plant.ended()) {
      outcome = *end;
      if (outcome == Outcome::goal) rec.events.push_back({Event::Kind::goal, t1, ""});
      if (outcome == Outcome::timeout) rec.events.push_back({Event::Kind::timeout, t1, ""});
      break;
    }
    if (opt.on_step && !opt.on_step(t1)) {
      rec.events.push_back({Event::Kind::timeout, t1, ""});
      break;
    }
    // The planner declared the goal from its odometry and the robot has come to rest outside it.
    const BodyKinematics& r = rec.frames.back().bodies[0];
    if (goal_declared && std::abs(r.v) < kRestV && std::abs(r.w) < kRestW) {
      outcome = Outcome::stopped_short;
      break;
    }
  }
  if (opt.realtime) {
    planning_loop.stop();
    planning_ms = planning_loop.cycle_ms();
  }
  if (fault.raised()) {
    outcome = Outcome::fault;
    sum.fault = fault.what();
  }

  plant.summarize(plant.final_outcome(outcome), sum);
  sum.failure_cause = failure_cause(sum.outcome, contact);
  const auto& st = planner.stats();
  sum.planning_cycles = st.planning_cycles;
  sum.control_cycles = st.control_cycles;
  sum.sensing_cycles = st.sensing_cycles;
  sum.trajectory_switches = st.trajectory_switches;
  sum.planning_cycle_ms = moments(planning_ms);
  sum.control_cycle_s = moments(st.control_cycle_lengths);
  planner.report(sum.planner_report);
  if (clairvoyant) sum.planner_report.push_back({"motion_error", 0.0, "off (" + sc.planner.mode + ")", true});
  sum.wall_time = seconds_since(wall0);
  sum.realtime_factor = sum.wall_time > 0.0 ? sum.sim_time / sum.wall_time : 0.0;
  return result;
}

}  // namespace ramp::sim
