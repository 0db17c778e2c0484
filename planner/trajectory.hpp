#pragma once
// A trajectory in configuration-time space: typed segments (straight, rotation in place, Bezier
// curve, circular arc), each evaluated analytically from its own 1-DOF profile, plus samples at a
// fixed step.
// Times are absolute: the trajectory starts at start_time() (not 0), because the planner
// concatenates pieces of trajectories at control cycles.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "planner/bezier.hpp"
#include "planner/motion_profile.hpp"
#include "planner/path.hpp"
#include "planner/trajectory_state.hpp"

namespace ramp::planner {

enum class SegmentType : std::uint8_t {
  straight,  ///< along a fixed heading, distance profile (may brake to rest)
  rotate,    ///< in place, angle profile; also a hold (empty profile)
  bezier,    ///< quadratic Bezier curve, u-profile: the non-holonomic part
  arc,       ///< circular arc of constant curvature, distance profile (a Dubins path's turns)
};

const char* to_string(SegmentType t);

struct Segment {
  SegmentType type{SegmentType::straight};
  double t_begin{0.0};  ///< absolute start [s]
  double t_end{0.0};    ///< absolute end [s]
  double t_ref{0.0};    ///< absolute time of the profile's t = 0 [s]; < t_begin when clipped
  Vec2 origin{0.0, 0.0};  ///< straight: point at profile distance 0; rotate: the position; arc: the centre [m]
  Vec2 dir{1.0, 0.0};     ///< straight: unit direction of travel
  double theta0{0.0};     ///< straight: heading; rotate: heading at profile angle 0; arc: at distance 0 [rad]
  double curvature{0.0};  ///< arc: signed curvature 1/R, > 0 turning left [1/m]
  Profile1D profile;      ///< straight, arc: distance [m]; rotate: angle turned [rad]; bezier: u [-]
  BezierCurve curve;      ///< bezier only

  double duration() const { return t_end - t_begin; }
  /// State at absolute time t, clamped to [t_begin, t_end].
  TrajectoryState state_at(double t) const;
  /// The same into out, with the profile's phase hint (for increasing times, see Profile1D).
  void eval(double t, int& phase, TrajectoryState& out) const;
  /// Only out's position (x, y) as eval() computes it, the same numbers; the rest of out is left
  /// as it is (what a translation leaves unchanged).
  void eval_position(double t, int& phase, TrajectoryState& out) const;
};

/// A contiguous run of samples (pointer range).
struct SampleRange {
  const TrajectoryState* first{nullptr};
  const TrajectoryState* last{nullptr};
  const TrajectoryState* begin() const { return first; }
  const TrajectoryState* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  bool empty() const { return first == last; }
};

class Trajectory {
 public:
  /// Empty trajectory starting at `start` (its t is the start time). Keeps storage.
  void reset(const TrajectoryState& start);

  /// Append at end_time(): straight from `from` along unit `dir`, driven by distance profile s.
  void add_straight(const Vec2& from, const Vec2& dir, const Profile1D& s);
  /// Append a rotation in place at `at` from heading theta0, driven by angle profile q.
  void add_rotation(const Vec2& at, double theta0, const Profile1D& q);
  /// Append a Bezier curve driven by u-profile u (from u = 0 to u = 1).
  void add_bezier(const BezierCurve& c, const Profile1D& u);
  /// Append a circular arc from `from` at heading theta0 with signed curvature (nonzero, > 0
  /// turning left), driven by distance profile s.
  void add_arc(const Vec2& from, double theta0, double curvature, const Profile1D& s);
  /// Append src's segments overlapping [t_a, t_b], clipped (t_a must be end_time()); beyond
  /// src's end the robot holds src's last state.
  void append_portion(const Trajectory& src, double t_a, double t_b);
  /// Sample at start_time() + k dt [s] (k = 0, 1, ...) and at end_time(). Call after the last add.
  /// The samples are computed when first asked for (samples(), samples_between()), in time
  /// order and only as far as asked: a check that stops at an early collision does not pay for
  /// the rest. The numbers are those of sampling the whole trajectory at once. So the const
  /// accessors below write the samples' cache: a Trajectory is not read from two threads at once.
  void finish(double dt);
  /// Rigid shift of every position (start, segments, curves, samples, knots) by d [m]; times,
  /// headings and speeds unchanged (the planner's adjust).
  void translate(const Vec2& d);

  double start_time() const { return start_.t; }  ///< [s]
  double end_time() const { return end_time_; }   ///< [s]
  double duration() const { return end_time_ - start_.t; }  ///< T [s]
  /// Exact state from the segments at absolute time t, clamped to [start_time, end_time].
  TrajectoryState state_at(double t) const;
  TrajectoryState start_state() const { return state_at(start_.t); }
  TrajectoryState end_state() const { return state_at(end_time_); }

  const std::vector<Segment>& segments() const { return segments_; }
  /// All samples (empty before finish()).
  const std::vector<TrajectoryState>& samples() const {
    sample_until(kNoLimit);
    return samples_;
  }
  double sample_step() const { return dt_; }  ///< [s]
  /// Samples with t in [t_a, t_b]. The range stays valid until the trajectory is changed (asking
  /// for more samples does not move those already taken).
  SampleRange samples_between(double t_a, double t_b) const;
  /// Index of the first sample at or after t_a: samples_up_to(first, n, t_b) then gives samples
  /// first, first + 1, ... as far as the n-th or the last with t <= t_b, computing no more.
  std::size_t first_sample_at(double t_a) const;
  SampleRange samples_up_to(std::size_t first, std::size_t n, double t_b) const;

  /// End of the last Bezier curve, start_time() if there is none [s].
  double nonholonomic_end_time() const { return nonholonomic_end_; }
  /// |start heading - direction of the path's first segment| [rad] (the cost's dtheta).
  double heading_change() const { return heading_change_; }
  void set_heading_change(double dtheta) { heading_change_ = dtheta; }
  /// The holonomic path this trajectory was built from (its genome).
  const Knots& knots() const { return knots_; }
  void set_knots(const Knots& k) { knots_.assign(k.begin(), k.end()); }

 private:
  static constexpr double kNoLimit = 1e300;
  Segment& push(SegmentType type, double duration);
  /// Compute the samples with t <= t_b not computed yet (the samples at k dt, then the end's).
  void sample_until(double t_b) const;
  /// Time of the next sample to compute: k dt, or the end's once those are done [s].
  double next_sample_time() const;
  /// Index of the first computed sample at or after t_a.
  std::size_t index_at(double t_a) const;
  /// The sample at start_time() + k dt into out (only its position: positions_only), walking
  /// the segments from seg at profile phase `phase` (both updated; times increase).
  void eval_sample(long k, std::size_t& seg, int& phase, bool positions_only, TrajectoryState& out) const;
  void make_room() const;
  /// The next sample of the sampling at dt_; false when there is none left.
  bool sample_next() const;

  TrajectoryState start_;
  double end_time_{0.0};
  double dt_{0.1};
  double nonholonomic_end_{0.0};
  double heading_change_{0.0};
  std::vector<Segment> segments_;
  Knots knots_;
  // The samples' cache: samples_ holds those computed so far, with room for all (so that
  // computing more never moves them); the sampling goes on at step next_k_ of last_k_ (then the
  // end's sample), in segment seg_ at profile phase phase_.
  mutable std::vector<TrajectoryState> samples_;
  long last_k_{-1};
  mutable long next_k_{0};
  mutable std::size_t seg_{0};
  mutable int phase_{0};
  mutable bool complete_{true};
};

}  // namespace ramp::planner
