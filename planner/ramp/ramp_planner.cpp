// RAMP-H (paper Sec. III, Algorithm 1) in a lockstep-friendly form: every procedure runs when
// its cycle is called, at the time it is given.
//
//   start    initial population of random holonomic paths, converted to hybrid trajectories,
//            evaluated; the first control cycle puts the robot on the best.
//   control  (at next_control_time) switch to the best trajectory; the population's paths now
//            start at s_cc, the state of the executing trajectory at the end of the new control
//            cycle's window; each is converted by the transition search of Sec. III-B; the next
//            control cycle is the earliest start of a transition (adaptive control cycles).
//   plan     adjust (offset by the robot's deviation), modify (genetic operators, elitist
//            replacement); while paused, replan every path from where the robot stands.
//   sense    new obstacle predictions; re-evaluate and re-rank; imminent-collision check of
//            the executing trajectory (pause), or of the best replanned one (resume).
// The holonomic mode runs the same cycles on trajectories of straight segments with
// stop-and-rotate at knots: switching means stopping and turning.

#include "planner/ramp/ramp_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planner/collision_checker.hpp"
#include "planner/input_checks.hpp"
#include "planner/population.hpp"
#include "planner/ramp/escape.hpp"
#include "planner/rng.hpp"
#include "planner/trajectory_builder_detail.hpp"

namespace ramp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEps = 1e-9;

/// Start of the braking phase of a straight segment that ends at rest, or its start.
double brake_start(const Segment& s) {
  const Profile1D& p = s.profile;
  const int n = p.phase_count();
  if (n == 0) return s.t_begin;
  if (std::abs(p.end().v) > 1e-6) return s.t_end;  // does not end at rest
  if (p.phase_acceleration(n - 1) * p.sample(p.duration() - p.phase_duration(n - 1)).v >= 0.0) return s.t_end;
  return std::max(s.t_begin, s.t_ref + p.duration() - p.phase_duration(n - 1));
}

}  // namespace

class RampPlanner::Impl {
 public:
  Impl(const PlannerParams& p, const RobotModel& r, const Task& t, std::uint64_t seed, bool hybrid_mode)
      : params(p),
        robot(r),
        task(t),
        is_hybrid(hybrid_mode),
        rng(Rng::stream(seed, 3)),
        terms(make_cost_terms(p.cost)) {
    query.robot = &robot.footprint;
    query.margin = p.collision.safety_margin;
    query.margin_growth = p.collision.margin_growth;
    query.goal = t.goal;
    query.goal_radius = t.goal_tolerance;
    query.exact = p.collision.exact_footprints;
    // Gaps the clearance cost ignores need not be measured (the broad phase skips them).
    query.clearance_cap = p.cost.clearance_weight > 0.0 ? p.cost.clearance_distance : 0.0;
    query.bins = &bins;  // filled at each sensing cycle with the obstacles
    // The centre keeps off walls and the world's edge.
    query.keep_centre_in(centre_bounds(t, r.footprint.radius, p.collision.safety_margin, p.collision.edge_clearance));
    // Knots where the robot's centre may be: in the region, and inside walls that far from them.
    const Vec2 lo = query.lo.cwiseMax(Vec2(0.0, 0.0)), hi = query.hi.cwiseMin(t.region);
    knot_box = KnotBox(lo.cwiseMin(0.5 * (lo + hi)), hi.cwiseMax(0.5 * (lo + hi)));
  }

  PlannerParams params;
  std::function<double()> clock;  ///< real-time runs only: the time budget's clock [s]
  RobotModel robot;
  Task task;
  bool is_hybrid;  ///< RAMP-H; false: the holonomic baseline
  KnotBox knot_box{Vec2(0.0, 0.0)};  ///< where knots (and a backing-off robot's centre) may be
  Rng rng;
  std::vector<std::unique_ptr<CostTerm>> terms;
  CollisionQuery query;
  PlannerStats stats;

  bool started{false};
  bool at_goal{false};
  bool paused{false};
  bool under_way{false};                ///< the robot has driven at w_max min_radius (command)
  double t_pause{0.0};                  ///< when the current pause began [s]
  BodyState odom;                       ///< latest odometry
  std::vector<PredictedObstacle> obstacles;
  PredictionBins bins;                  ///< the obstacles' predictions binned for the broad phase

  std::vector<Member> pop;
  std::uint64_t next_id{1};
  std::int64_t children{0};  ///< children made by modify, all cycles
  Trajectory exec;                      ///< what the robot follows
  std::uint64_t exec_id{0};             ///< member it came from
  bool has_exec{false};
  bool exec_clear{false};               ///< exec was predicted collision-free at its last check
  double window_to{0.0};                ///< where the population's paths start: s_cc's time [s]
  double next_cc{kInf};                 ///< next control cycle [s]
  double last_cc{-1.0};
  bool reprepared{false};               ///< this control cycle was re-prepared for a danger
  Vec2 offset{0.0, 0.0};                ///< adjust: offset applied to the population [m]
  Trajectory scratch;
  Trajectory tail;                      ///< the new part of a trajectory that follows exec's portion
  bool window_at_rest{false};           ///< exec stops (to turn in place) at window_to
  Trajectory standing;                  ///< a robot that stays where it is (pause decisions)
  Trajectory evade;                     ///< backing off while paused
  Trajectory scratch_escape;            ///< an escape that may replace evade
  bool evading{false};

  bool hybrid() const { return is_hybrid; }

  // ---- conversion -------------------------------------------------------------------------

  /// Heading of the robot where member m's path starts [rad].
  double start_heading() const { return paused || !has_exec ? odom.pose.theta : exec.state_at(window_to).theta; }

  /// With arc_turns, once under way, a hybrid robot never turns in place: where it would, it
  /// backs along an arc of the turning radius onto its way (reverse_then_hybrid), a car's turn.
  bool no_turn_in_place() const { return hybrid() && params.trajectory.arc_turns && has_exec; }

  /// May a hybrid robot standing at time t leave other than along its heading or on an arc
  /// forward: by a turn in place, or (no_turn_in_place) backing along an arc? At the start, yes;
  /// with arc_turns, once under way, not while it has been paused for less than replan_after (a
  /// robot that waits a moment finds an arc out clear; one stopped indefinitely turns round).
  bool may_turn_in_place(double t) const {
    return !(params.trajectory.arc_turns && has_exec && paused && t - t_pause < params.imminent.replan_after);
  }

  /// Build m's trajectory from a state of the robot (start, or standing after a pause).
  void convert_from_state(Member& m, const TrajectoryState& s) {
    m.knots.front() = s.position();
    const Path path{m.knots};
    const BuildStatus st = hybrid() ? build_hybrid(path, s, robot.limits, params.trajectory, m.trajectory)
                                    : build_holonomic(path, s, robot.limits, params.trajectory, m.trajectory);
    // Once under way, a hybrid robot takes its first knot in a curve (unless knot_stops).
    const bool stops = st == BuildStatus::stop_at_knot && hybrid() && has_exec && !params.control.knot_stops;
    const bool turns = st == BuildStatus::rotate_at_start && hybrid() && no_turn_in_place();
    m.switchable = st != BuildStatus::no_switch && st != BuildStatus::invalid_input && !stops && !turns;
    m.t_switch = s.t;
  }

  /// Build m's trajectory as a switch from the executing one, leaving it at or after t_from:
  /// hybrid: the transition search of Sec. III-B; from a stop of the executing trajectory (or
  /// in holonomic mode): its portion up to window_to, then a new trajectory from that state.
  void convert_from_exec(Member& m, double t_from) {
    const Path path{m.knots};
    if (hybrid() && !window_at_rest) {
      double t_switch = 0.0;
      const BuildStatus st = build_transition(exec, t_from, window_to, params.control.transition_steps, path,
                                              robot.limits, params.trajectory, m.trajectory, t_switch);
      m.switchable = st == BuildStatus::ok || (st == BuildStatus::stop_at_knot && params.control.knot_stops);
      m.t_switch = t_switch;
      if (!m.switchable && m.id == exec_id && params.control.keep_executing) {
        // No transition onto its own path: staying on the executing trajectory is still an option.
        m.trajectory = exec;
        m.switchable = true;
        m.t_switch = window_to;
        return;
      }
      // A switch past knots too sharp to curve through (skip_tight_knots) drops them from the path.
      if (m.switchable && m.trajectory.knots().size() < m.knots.size()) m.knots = m.trajectory.knots();
      return;
    }
    m.t_switch = window_to;
    m.switchable = true;
    if (!hybrid() && m.id == exec_id) {
      m.trajectory = exec;
      return;
    }
    const TrajectoryState s = exec.state_at(window_to);
    const bool built = hybrid() ? rotate_then_hybrid(path, s, tail)
                                : build_holonomic(path, s, robot.limits, params.trajectory, tail) !=
                                      BuildStatus::invalid_input;
    if (!built) {
      m.switchable = false;
      return;
    }
    m.trajectory.reset(exec.state_at(t_from));
    m.trajectory.append_portion(exec, t_from, window_to);
    m.trajectory.append_portion(tail, window_to, tail.end_time());
    m.trajectory.set_knots(m.knots);
    m.trajectory.set_heading_change(tail.heading_change());
    m.trajectory.finish(params.trajectory.dt);
  }

  /// A robot at rest in state s: turn in place to face K1, then the hybrid trajectory of the
  /// path from there (into `out`). False if it cannot be built.
  bool rotate_then_hybrid(const Path& path, const TrajectoryState& s, Trajectory& out) {
    if (path.knots.size() < 2) return false;
    const Vec2 d = path.knots[1] - path.knots[0];
    if (d.norm() < 1e-9) return false;
    const double turn = wrap_angle(std::atan2(d.y(), d.x()) - s.theta);
    ProfileInput in;
    in.pt = turn;
    in.vmax = robot.limits.w;
    in.amax = robot.limits.alpha;
    Profile1D q;
    if (compute_profile(in, q) != ProfileStatus::ok) return false;
    TrajectoryState aligned = s;
    aligned.t = s.t + q.duration();
    aligned.theta = wrap_angle(s.theta + turn);
    return first_then_hybrid(path, path, s, aligned, turn, false, out,
                             [&](Trajectory& t) { t.add_rotation(s.position(), s.theta, q); });
  }

  /// Into out: a robot at rest in state s first moves by what add_first appends to `aligned`
  /// (where it stands at rest, heading at K1), then follows the hybrid trajectory of `from`
  /// (`path` with its first knot where `aligned` stands). False if that cannot be built, or
  /// (no_turn) would begin with a turn in place.
  template <class AddFirst>
  bool first_then_hybrid(const Path& path, const Path& from, const TrajectoryState& s, TrajectoryState aligned,
                         double turn, bool no_turn, Trajectory& out, AddFirst&& add_first) {
    aligned.v = aligned.w = aligned.a = aligned.alpha = 0.0;
    const BuildStatus st = build_hybrid(from, aligned, robot.limits, params.trajectory, scratch);
    if (st == BuildStatus::invalid_input || (no_turn && st == BuildStatus::rotate_at_start)) return false;
    TrajectoryState start = s;
    start.v = start.w = start.a = start.alpha = 0.0;
    out.reset(start);
    add_first(out);
    out.append_portion(scratch, aligned.t, scratch.end_time());
    out.set_knots(path.knots);
    out.set_heading_change(std::abs(turn));
    out.finish(params.trajectory.dt);
    return true;
  }

  /// A robot at rest in state s: back along an arc of the turning radius (the heading turning
  /// toward K1, speed and turn rate within the limits) until the heading points at K1 from the
  /// arc's end, then the hybrid trajectory of the path from there (into `out`). False if no arc
  /// of at most half a turn gets there, or no trajectory could be built.
  bool reverse_then_hybrid(const Path& path, const TrajectoryState& s, Trajectory& out) {
    if (path.knots.size() < 2) return false;
    const Vec2 p = s.position(), k1 = path.knots[1];
    if ((k1 - p).norm() < 1e-9) return false;
    const double turn = wrap_angle(std::atan2(k1.y() - p.y(), k1.x() - p.x()) - s.theta);
    if (std::abs(turn) < 1e-6) return false;
    const double r = robot.limits.min_radius;
    detail::ArcTurn arc;
    if (!detail::arc_toward(p, s.theta, k1, r, arc, true) || arc.length > kPi * r * (1.0 + 1e-12)) return false;
    const Vec2 at = arc.end;
    if ((k1 - at).norm() <= params.trajectory.min_segment_length) return false;
    ProfileInput in;
    in.pt = -arc.length;
    in.vmax = std::min(robot.limits.v, robot.limits.w * r);
    in.amax = std::min(robot.limits.a, robot.limits.alpha * r);
    Profile1D prof;
    if (compute_profile(in, prof) != ProfileStatus::ok) return false;
    TrajectoryState aligned = s;
    aligned.t = s.t + prof.duration();
    aligned.x = at.x();
    aligned.y = at.y();
    aligned.theta = arc.heading;
    Knots from_there = path.knots;
    from_there.front() = at;
    return first_then_hybrid(path, Path{from_there}, s, aligned, turn, true, out,
                             [&](Trajectory& t) { t.add_arc(p, s.theta, arc.curvature, prof); });
  }

  /// A standing robot that cannot leave along its heading: an arc of the turning radius onto K1
  /// at once, no transition first (arc), or else (not arc) a turn in place to K1, or with
  /// no_turn_in_place an arc backwards onto it; then hybrid.
  void convert_turn_first(Member& m, const TrajectoryState& s, bool arc) {
    m.knots.front() = s.position();
    if (arc) {
      TrajectoryParams arc_first = params.trajectory;
      arc_first.transition_length_steps = 0;
      const BuildStatus st = build_hybrid(Path{m.knots}, s, robot.limits, arc_first, m.trajectory);
      m.switchable = st == BuildStatus::ok || st == BuildStatus::stop_at_knot;
    } else if (no_turn_in_place()) {
      m.switchable = reverse_then_hybrid(Path{m.knots}, s, m.trajectory);
    } else {
      m.switchable = rotate_then_hybrid(Path{m.knots}, s, m.trajectory);
    }
    m.t_switch = s.t;
  }

  // ---- evaluation -------------------------------------------------------------------------

  /// End of the portion of tr checked for collisions at time t: its non-holonomic part, and at
  /// least min_horizon ahead.
  double check_end(const Trajectory& tr, double t) const {
    return std::min(tr.end_time(), std::max(tr.nonholonomic_end_time(), t + params.collision.min_horizon));
  }

  void evaluate(Member& m, double t) {
    Evaluation& e = m.eval;
    e = Evaluation{};
    if (!m.switchable) {
      e.feasible = false;
      e.collision_time = 0.0;
      e.duration = kInf;
      total_cost(terms, e);
      return;
    }
    const Trajectory& tr = m.trajectory;
    e.duration = std::max(0.0, tr.end_time() - t);
    if (m.knots.size() >= 2) {
      const Vec2 d = m.knots[1] - m.knots[0];
      e.heading_change = d.norm() > 1e-9 ? std::abs(wrap_angle(std::atan2(d.y(), d.x()) - start_heading())) : 0.0;
    }
    const CollisionResult c = check_collisions(tr, t, check_end(tr, t), tr.end_time(), obstacles, query);
    e.clearance = c.clearance;
    if (std::isfinite(c.time)) {
      e.feasible = false;
      e.collision_time = c.time - t;
    }
    total_cost(terms, e);
  }

  void evaluate_all(double t) {
    for (Member& m : pop) evaluate(m, t);
  }

  int exec_member() const {
    for (int i = 0; i < static_cast<int>(pop.size()); ++i)
      if (pop[i].id == exec_id) return i;
    return -1;
  }

  // ---- control cycles ---------------------------------------------------------------------

  /// End of the window of a control cycle starting at t on the executing trajectory: the nominal
  /// period, but before the robot would brake for a stop or turn in place, and not inside a
  /// curve. When the robot is to stop and turn in place soon, the window ends at the stop
  /// (at_rest): from there every path may start in its own direction.
  double window_end(double t, double period, bool& at_rest) const {
    const ControlParams& c = params.control;
    at_rest = false;
    double to = std::min(t + period, exec.end_time());
    const auto& segs = exec.segments();
    for (std::size_t i = 0; i < segs.size(); ++i) {
      const Segment& s = segs[i];
      if (s.t_end <= t + kEps) continue;
      if (s.type == SegmentType::rotate && s.duration() > kEps) {
        // At rest before a turn in place, or after the one under way.
        const double rest = s.t_begin > t + kEps ? s.t_begin : s.t_end;
        if (rest <= t + 2.0 * period) {
          at_rest = true;
          return rest;
        }
        to = std::min(to, s.t_begin);
        break;
      }
      if (s.type == SegmentType::straight) {
        const double b = brake_start(s);
        if (b < s.t_end - kEps && b < exec.end_time() - kEps) {
          const bool turn_next = i + 1 < segs.size() && segs[i + 1].type == SegmentType::rotate;
          if (turn_next && s.t_end <= t + 2.0 * period && s.t_end >= t + c.min_period) {
            at_rest = true;
            return s.t_end;
          }
          to = std::min(to, b);
          break;
        }
      }
    }
    // Not inside a Bezier curve: move to its end if that is near, else to its start.
    for (const Segment& s : exec.segments()) {
      if (s.type != SegmentType::bezier || !(s.t_begin < to - kEps && to < s.t_end - kEps)) continue;
      if (s.t_end <= t + period * 1.5) to = s.t_end;
      else if (s.t_begin >= t + c.min_period) to = s.t_begin;
      break;
    }
    return std::min(std::max(to, t + c.min_period), exec.end_time());
  }

  /// Knots of the executing path still ahead at time t_to.
  Knots remaining_knots(double t_to) const {
    const Knots& k = exec.knots();
    Knots out{exec.state_at(t_to).position()};
    if (k.empty()) {
      out.push_back(task.goal);
      return out;
    }
    const auto& samples = exec.samples();
    std::size_t first = 1;
    for (; first + 1 < k.size(); ++first) {
      // A knot is passed when the trajectory's closest approach to it is before t_to.
      double best = kInf, t_best = 0.0;
      for (const TrajectoryState& s : samples) {
        const double d = (s.position() - k[first]).squaredNorm();
        if (d < best) best = d, t_best = s.t;
      }
      if (t_best > t_to + kEps) break;
    }
    for (std::size_t i = first; i < k.size(); ++i)
      if (i + 1 == k.size() || (k[i] - out.back()).norm() >= params.modify.min_knot_spacing) out.push_back(k[i]);
    // Every path ends at the goal, which stays where it is: adjust's offsets move the executing
    // trajectory's knots with it, and would otherwise carry the goal along, one switch at a time.
    out.back() = task.goal;
    return out;
  }

  /// Put the robot on member b at time t (a control cycle), then prepare the next cycle.
  void count_control_cycle(double t) {
    ++stats.control_cycles;
    if (last_cc >= 0.0) stats.control_cycle_lengths.push_back(t - last_cc);
    last_cc = t;
  }

  void switch_to(int b, double t) {
    count_control_cycle(t);
    if (has_exec && pop[b].id != exec_id) ++stats.trajectory_switches;
    exec = pop[b].trajectory;
    exec_id = pop[b].id;
    exec_clear = pop[b].eval.feasible;
    has_exec = true;
    offset = Vec2(0.0, 0.0);
    reprepared = false;
    prepare_cycle(t, params.control.period);
  }

  /// New control cycle at t: the population's paths start at s_cc, `period` ahead (less in
  /// an emergency), converted as switches.
  void prepare_cycle(double t, double period) {
    if (exec.end_time() - t < params.control.min_period) {
      next_cc = kInf;  // final approach: the executing trajectory ends at the goal
      window_to = exec.end_time();
      window_at_rest = false;
      return;
    }
    window_to = window_end(t, period, window_at_rest);
    const Vec2 s_cc = exec.state_at(window_to).position();
    for (Member& m : pop) {
      if (m.id == exec_id) {
        m.knots = remaining_knots(window_to);
      } else {
        m.knots.front() = s_cc;
        while (m.knots.size() > 2 && (m.knots[1] - s_cc).norm() < params.modify.min_knot_spacing)
          m.knots.erase(m.knots.begin() + 1);
      }
      convert_from_exec(m, t);
      evaluate(m, t);
    }
    next_cc = window_to;
    if (hybrid())
      for (const Member& m : pop)
        if (m.switchable) next_cc = std::min(next_cc, std::max(m.t_switch, t + kEps));
  }

  // ---- adjust, modify ---------------------------------------------------------------------

  /// Sec. III-D1: the robot's deviation from where its trajectory expects it offsets the
  /// population, whose trajectories then start where the robot will really be.
  void adjust(double t) {
    if (!has_exec) return;
    const Vec2 d = position(odom) - exec.state_at(t).position();
    const Vec2 change = d - offset;
    if (change.norm() < params.adjust.threshold) return;
    for (Member& m : pop) {
      m.trajectory.translate(change);
      m.knots.front() += change;
    }
    offset = d;
  }

  /// Sec. III-D2: a few children by one genetic operator each, elitist replacement.
  void modify(double t) {
    if (pop.empty()) return;
    const ModifyParams& mp = params.modify;
    const TrajectoryState standing = to_trajectory_state(odom);
    // With a clock and a time budget, children_per_cycle is the least: more follow until the
    // budget is spent (anytime); the clock is read once per child.
    const bool timed = clock && mp.time_budget_ms > 0.0;
    const double deadline = timed ? clock() + 1e-3 * mp.time_budget_ms : 0.0;
    for (int c = 0; c < mp.children_per_cycle || (timed && clock() < deadline); ++c) {
      // One operator drawn uniformly among those that apply to the parent (a path with no
      // knot between start and goal can only take an insert).
      const std::size_t a = rng.below(static_cast<std::uint32_t>(pop.size()));
      std::size_t b = a;
      if (pop.size() >= 2) {
        b = rng.below(static_cast<std::uint32_t>(pop.size() - 1));
        if (b >= a) ++b;
      }
      const int interior = static_cast<int>(pop[a].knots.size()) - 2;
      Operator ops[kOperatorCount];
      int n_ops = 0;
      if (interior < mp.max_interior_knots) ops[n_ops++] = Operator::insert;
      if (interior >= 1) ops[n_ops++] = Operator::remove, ops[n_ops++] = Operator::change;
      if (interior >= 2) ops[n_ops++] = Operator::swap;
      if (b != a && pop[a].knots != pop[b].knots) ops[n_ops++] = Operator::crossover;
      if (n_ops == 0) continue;
      const Operator op = ops[rng.below(static_cast<std::uint32_t>(n_ops))];
      Member child;
      child.knots = pop[a].knots;
      const bool ok = op == Operator::crossover ? crossover(pop[a].knots, pop[b].knots, child.knots, knot_box, mp, rng)
                                                : apply(op, child.knots, knot_box, mp, rng);
      if (!ok) continue;
      child.id = next_id++;
      ++children;
      if (paused) {
        convert_from_state(child, standing);
      } else {
        convert_from_exec(child, std::max(t, std::min(next_cc, window_to)));
        if (offset.squaredNorm() > 0.0) {
          child.trajectory.translate(offset);
          child.knots.front() += offset;
        }
      }
      evaluate(child, t);
      if (!child.switchable) continue;
      const int victim = replacement_index(pop, child.eval, best_index(pop), paused ? -1 : exec_member(), rng);
      if (victim >= 0) pop[victim] = std::move(child);
    }
  }

  /// While paused (and at the start): every path from where the robot stands; where that is
  /// predicted to collide (or would turn in place where it may not), turning first: with
  /// arc_turns, once under way, on an arc at once, and only if that collides as well and
  /// may_turn_in_place says yes, backing along an arc (at the start: turning in place), and with
  /// turn_when_stuck, if that collides too, turning in place.
  void replan_from_standing(double t) {
    const TrajectoryState s = to_trajectory_state(odom);
    const bool arcs = params.trajectory.arc_turns && has_exec;
    const bool in_place = may_turn_in_place(t);
    for (Member& m : pop) {
      convert_from_state(m, s);
      evaluate(m, t);
      if (!hybrid() || std::abs(odom.v) > 1e-3) continue;
      // m's path built by `build` (which sets switchable and the trajectory) replaces m if better.
      const auto try_instead = [&](auto&& build) {
        Member alt;
        alt.id = m.id;
        alt.knots = m.knots;
        alt.knots.front() = s.position();
        alt.t_switch = s.t;
        build(alt);
        if (!alt.switchable) return;
        evaluate(alt, t);
        if (rank_less(alt.eval, m.eval)) m = std::move(alt);
      };
      for (const bool arc : {true, false}) {
        if (m.eval.feasible || (arc ? !arcs : !in_place)) continue;
        try_instead([&](Member& alt) { convert_turn_first(alt, s, arc); });
        // Stopped indefinitely where backing along an arc finds no way: a turn in place.
        if (!arc && no_turn_in_place() && params.imminent.turn_when_stuck && !m.eval.feasible)
          try_instead([&](Member& alt) { alt.switchable = rotate_then_hybrid(Path{alt.knots}, s, alt.trajectory); });
      }
    }
  }

  /// Convert every path from where the robot stands and put it on the best (start, or a
  /// start that found nothing to follow). False if no trajectory could be built.
  bool board(double t) {
    replan_from_standing(t);
    const int b = best_index(pop);
    if (b < 0 || !pop[b].switchable) return false;
    switch_to(b, t);
    return true;
  }

  /// The escapes of planner/ramp/escape.hpp from where the robot is at t.
  EscapeParams escape_params() const {
    EscapeParams e;
    e.limits = robot.limits;
    e.distance = params.imminent.evade_distance;
    e.arcs = params.imminent.escape_arcs;
    e.hybrid = hybrid();
    e.box = knot_box;
    e.dt = params.trajectory.dt;
    return e;
  }
  TrajectoryState state_now(double t) const {
    TrajectoryState s = to_trajectory_state(odom);
    s.t = t;
    return s;
  }
  /// Back off along the heading by up to evade_distance (into `evade`).
  bool build_evade(double t) { return back_off(state_now(t), escape_params(), evade); }
  /// The escape hit last within the horizon (into `out`), its first collision.
  double build_escape(double t, double horizon, Trajectory& out) {
    return best_escape(state_now(t), horizon, escape_params(), obstacles, query, out);
  }

  /// First predicted collision of the robot standing where its odometry puts it, within
  /// [t, t + horizon]; +inf if none.
  double standing_collision(double t, double horizon) {
    TrajectoryState s = to_trajectory_state(odom);
    s.t = t;
    s.v = s.w = 0.0;
    Profile1D hold;
    hold.reset(0.0, 0.0);
    hold.add_phase(horizon, 0.0);
    standing.reset(s);
    standing.add_rotation(s.position(), s.theta, hold);
    standing.finish(params.trajectory.dt);
    return first_collision(standing, t, t + horizon, obstacles, query);
  }

  bool near_goal(const BodyState& s) const { return planner::near_goal(s, task); }
};

RampPlanner::RampPlanner(const PlannerParams& params, const RobotModel& robot, const Task& task, std::uint64_t seed,
                         bool hybrid, std::function<double()> clock)
    : impl_(std::make_unique<Impl>(params, robot, task, seed, hybrid)) {
  impl_->clock = std::move(clock);
}
RampPlanner::~RampPlanner() = default;

Status RampPlanner::start(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  m.started = true;
  m.odom = odometry;
  m.pop.clear();
  for (int i = 0; i < m.params.population; ++i) {
    Member mem;
    mem.id = m.next_id++;
    mem.knots = random_path(position(odometry), m.task.goal, m.knot_box, m.params.modify, m.rng);
    m.pop.push_back(std::move(mem));
  }
  return m.board(t) ? Status::ok : Status::no_trajectory;
}

Status RampPlanner::sense(double t, const std::vector<ObstacleObservation>& obstacles) {
  if (!std::isfinite(t) || !finite(obstacles)) return Status::invalid_input;
  Impl& m = *impl_;
  ++m.stats.sensing_cycles;
  m.obstacles.clear();
  for (const auto& o : obstacles) m.obstacles.push_back({o.footprint, predict(o, m.params.prediction, m.task)});
  m.bins.fill(m.obstacles, m.params.trajectory.dt);
  if (!m.started || m.at_goal || !m.has_exec) return Status::ok;

  m.evaluate_all(t);
  const double thresh = m.params.imminent.t_thresh;
  const double horizon = thresh + m.params.imminent.resume_margin;
  if (!m.paused) {
    // One check of the executing trajectory serves both questions below: a collision within
    // t_thresh (pause) and one anywhere on its checked portion (re-prepare the cycle).
    const double checked = m.check_end(m.exec, t);
    const double first = first_collision(m.exec, t, std::max(t + thresh, checked), m.obstacles, m.query);
    m.exec_clear = !std::isfinite(first);
    const double tc = first <= t + thresh ? first : kInf;
    if (std::isfinite(tc)) {
      // Pause, unless standing here would be hit no later than moving on (an obstacle coming
      // at the robot): then keep moving; the re-prepared cycle below looks for a way out.
      if (m.standing_collision(t, horizon) > tc) {
        m.paused = true;
        m.t_pause = t;
      } else if (m.params.imminent.escape_arcs && m.params.imminent.evade_distance > 0.0 &&
                 m.build_escape(t, horizon, m.evade) > tc) {
        m.paused = m.evading = true;  // escape now, then decide as a paused robot does
        m.t_pause = t;
      }
    }
    if (!m.paused && !m.reprepared && std::isfinite(m.next_cc) && first <= checked) {
      // A collision ahead on what the robot executes: switching at the next control cycle may
      // be too late, so convert the population as switches from a state just ahead (a short
      // control cycle, Sec. III-B), once per cycle.
      m.reprepared = true;
      m.prepare_cycle(t, m.params.control.min_period);
    }
  } else {
    // Resume once the way is clear: for the first replan_after seconds only on the path the
    // robot was following (the obstacle may move away, Sec. III-A), after that ("stopped
    // indefinitely", Sec. III-D1) on the best path replanned from where it stands. If standing
    // would be hit, take whichever of resuming, backing off and standing is hit last.
    const double standing = m.standing_collision(t, horizon);
    const bool danger = std::isfinite(standing);
    const int own = m.exec_member();
    const int b = danger || own < 0 || t - m.t_pause >= m.params.imminent.replan_after ? best_index(m.pop) : own;
    const double resume = b >= 0 && m.pop[b].switchable
                              ? first_collision(m.pop[b].trajectory, t, t + horizon, m.obstacles, m.query)
                              : -kInf;
    double back_off = -kInf;
    if (danger && m.params.imminent.evade_distance > 0.0) {
      // The escape under way while it stays clear; else backing off, or with escape_arcs the
      // escape hit last, the one under way included.
      const bool under_way = m.evading && t < m.evade.end_time();
      if (under_way) back_off = first_collision(m.evade, t, t + horizon, m.obstacles, m.query);
      if (!m.params.imminent.escape_arcs) {
        if (!under_way && (m.evading = m.build_evade(t)))
          back_off = first_collision(m.evade, t, t + horizon, m.obstacles, m.query);
      } else if (back_off != kInf) {
        const double escape = m.build_escape(t, horizon, m.scratch_escape);
        if (!under_way || escape > back_off) {
          std::swap(m.evade, m.scratch_escape);
          back_off = escape;
        }
        m.evading = back_off > -kInf;
      }
    }
    // Clear: nothing within the horizon, and (unless standing is in danger) nothing on the
    // checked portion either, so that the robot does not resume into a collision just beyond it.
    const bool clear = resume == kInf && (danger || !m.params.imminent.resume_feasible_only || m.pop[b].eval.feasible);
    if (clear || (resume > back_off && resume > standing)) {
      m.paused = false;
      m.evading = false;
      m.switch_to(b, t);
    } else {
      m.evading = back_off > standing;
    }
  }
  return m.paused ? Status::paused : Status::ok;
}

Status RampPlanner::plan(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  if (!m.started) return Status::no_trajectory;
  ++m.stats.planning_cycles;
  m.odom = odometry;
  if (m.at_goal || m.near_goal(odometry)) return Status::goal_reached;
  if (!m.has_exec) {
    m.board(t);
  } else if (m.paused) {
    m.replan_from_standing(t);
  } else {
    m.adjust(t);
    if (!std::isfinite(m.next_cc)) {
      // Final approach: nothing left to switch to. But adjust's offsets move the trajectory's
      // end as well: once it has ended outside the goal region, start again from where the
      // robot stands.
      if (t < m.exec.end_time() + m.params.control.min_period) return Status::ok;
      m.board(t);
    }
  }
  m.modify(t);
  return m.paused ? Status::paused : Status::ok;
}

Status RampPlanner::control(double t, const BodyState& odometry) {
  if (!std::isfinite(t) || !finite(odometry)) return Status::invalid_input;
  Impl& m = *impl_;
  if (!m.started) return Status::no_trajectory;
  m.odom = odometry;
  if (m.paused || m.at_goal || t < m.next_cc - kEps) return Status::ok;
  // The best member the robot can still switch onto now.
  int b = -1;
  for (int i = 0; i < static_cast<int>(m.pop.size()); ++i) {
    const Member& c = m.pop[i];
    if (!c.switchable || c.t_switch < t - 1e-6) continue;
    if (b < 0 || rank_less(c.eval, m.pop[b].eval)) b = i;
  }
  if (b < 0) {  // nothing to switch onto: the robot stays on its trajectory, a new cycle begins
    m.count_control_cycle(t);
    m.prepare_cycle(t, m.params.control.period);
    return Status::ok;
  }
  m.switch_to(b, t);
  return Status::ok;
}

double RampPlanner::next_control_time() const {
  const Impl& m = *impl_;
  return m.paused ? kInf : m.next_cc;
}

Twist RampPlanner::command(double t, const BodyState& odometry) {
  Impl& m = *impl_;
  if (!m.started || !finite(odometry)) return {};
  if (m.near_goal(odometry)) m.at_goal = true;
  if (m.at_goal) return {};
  if (m.paused) {
    if (!m.evading) return {};
    const TrajectoryState r = m.evade.state_at(t);
    return track({{r.x, r.y, r.theta}, r.v, r.w}, odometry.pose, m.robot.limits, m.params.tracking);
  }
  if (!m.has_exec) return {};
  const TrajectoryState r = m.exec.state_at(t);
  const Twist cmd = track({{r.x, r.y, r.theta}, r.v, r.w}, odometry.pose, m.robot.limits, m.params.tracking);
  // Once under way (driven at the turning radius's speed), a turn in place is the plan's (a
  // standing reference) or none.
  const Limits& lim = m.robot.limits;
  if (std::abs(odometry.v) >= lim.w * lim.min_radius) m.under_way = true;
  if (m.hybrid() && m.params.tracking.keep_radius && m.under_way && r.v != 0.0)
    return keep_turning_radius(cmd, {odometry.v, odometry.w}, lim);
  return cmd;
}

bool RampPlanner::paused() const { return impl_->paused; }
bool RampPlanner::goal_reached() const { return impl_->at_goal; }
const PlannerStats& RampPlanner::stats() const { return impl_->stats; }

ActivityReport RampPlanner::activity(double t) const {
  const Impl& m = *impl_;
  ActivityReport r;
  r.judged_clear = m.has_exec && m.exec_clear;
  if (m.at_goal) r.activity = Activity::at_goal;
  else if (m.paused) r.activity = m.evading ? Activity::backing_off : Activity::paused;
  else if (!m.has_exec) r.activity = Activity::none;
  else {
    r.activity = Activity::following;
    for (const Segment& s : m.exec.segments())
      if (s.t_begin <= t && t < s.t_end && s.type == SegmentType::rotate && std::abs(s.profile.end().p) > 1e-6)
        r.activity = Activity::turning;
  }
  return r;
}

void RampPlanner::snapshot(Snapshot& out) const {
  const Impl& m = *impl_;
  out = Snapshot{};
  out.t = m.odom.t;
  out.paused = m.paused;
  const auto view = [&](const Trajectory& tr, TrajectoryView& v) {
    for (const TrajectoryState& s : tr.samples_between(out.t, tr.end_time())) {
      v.points.push_back(s.position());
      if (s.t <= tr.nonholonomic_end_time()) v.nonholonomic_end = static_cast<int>(v.points.size());
    }
    v.knots = tr.knots();
  };
  for (const Member& mem : m.pop) {
    TrajectoryView v;
    view(mem.trajectory, v);
    v.feasible = mem.switchable && mem.eval.feasible;
    v.cost = mem.eval.cost;
    v.id = mem.id;
    out.population.push_back(std::move(v));
  }
  out.best = best_index(m.pop);
  if (m.has_exec) {
    view(m.exec, out.executing);
    out.executing.id = m.exec_id;
  }
  for (const PredictedObstacle& o : m.obstacles)
    out.predictions.push_back(predicted_centres(o.prediction, out.t, m.params.prediction.horizon, 0.2));
}

void RampPlanner::report(std::vector<ReportField>& out) const {
  out.push_back({"children_made", static_cast<double>(impl_->children), "", false});
}

}  // namespace ramp::planner
