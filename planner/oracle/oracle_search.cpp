#include "planner/oracle/oracle_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <queue>

#include "planner/footprint_overlap.hpp"
#include "planner/oracle/bin_table.hpp"
#include "planner/oracle/static_distance.hpp"

namespace ramp::planner {

const char* to_string(OracleStatus s) {
  switch (s) {
    case OracleStatus::found: return "found";
    case OracleStatus::none: return "none";
    case OracleStatus::budget: return "budget";
  }
  return "?";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

struct Node {
  DriveState s;
  int parent{-1};
  int depth{0};          ///< primitives from the start
  std::uint8_t prim{0};  ///< primitive that led here
  int goal_steps{0};     ///< > 0: the goal, reached after this many steps of prim (never expanded)
};

struct OpenItem {
  double f{0.0};  ///< time so far + heuristic [s]
  int depth{0};
  int node{0};
};

/// Lowest f first; among equal f the deeper node, then the older one.
struct OpenOrder {
  bool operator()(const OpenItem& a, const OpenItem& b) const {
    if (a.f != b.f) return a.f > b.f;
    if (a.depth != b.depth) return a.depth < b.depth;
    return a.node > b.node;
  }
};

struct Bin {
  double best_f{kInf};  ///< lowest f put on the open list in this bin
  bool closed{false};
};

/// Bounding circle of an obstacle over one primitive's time window.
struct WindowCircle {
  Vec2 centre{0.0, 0.0};
  double radius{0.0};  ///< [m], footprint included
};

class Search {
 public:
  Search(const ObstacleFuture& fut, const RobotModel& robot, const Task& task, const BodyState& start,
         const OracleParams& p)
      : fut_(fut), robot_(robot), task_(task), p_(p), lim_(robot.limits), dt_(fut.dt) {
    steps_per_prim_ = std::max(1, static_cast<int>(std::lround(p.primitive_time / dt_)));
    k0_ = static_cast<int>(std::lround(start.t / dt_));
    k_end_ = std::max(k0_, fut.step_count - 1);
    root_ = drive_state(start.pose, start.v, start.w);

    const int nv = std::max(2, p.speed_levels), nw = std::max(1, p.turn_levels);
    v_step_ = lim_.v / (nv - 1);
    w_step_ = nw > 1 ? 2.0 * lim_.w / (nw - 1) : 1.0;
    for (int i = 0; i < nv; ++i)
      for (int j = 0; j < nw; ++j) prims_.push_back({v_step_ * i, nw > 1 ? -lim_.w + w_step_ * j : 0.0});

    // The box the footprint must stay in: the region grown by the free margin, less our margin.
    const double m = task.region_margin - p.margin;
    lo_ = Vec2(-m, -m);
    hi_ = task.region + Vec2(m, m);
    bounded_ = std::isfinite(m);
    r_robot_ = robot.footprint.radius;
    if (bounded_) {
      std::vector<FixedObstacle> fixed;
      for (int i = 0; i < fut.count(); ++i)
        if (never_moves(i)) fixed.push_back({fut.footprints[i], fut.pose(0, i)});
      grid_.emplace(fixed, lo_, hi_, inscribed_radius(robot.footprint), p.margin, task.goal, task.goal_tolerance,
                    p.grid_cell);
    }
    // Bounding circles of the obstacles over each primitive's window (broad phase).
    const int windows = (k_end_ - k0_) / steps_per_prim_ + 1;
    windows_.resize(static_cast<std::size_t>(windows) * fut.count());
    for (int w = 0; w < windows; ++w) {
      for (int i = 0; i < fut.count(); ++i) {
        Vec2 a(kInf, kInf), b(-kInf, -kInf);
        for (int k = k0_ + w * steps_per_prim_; k <= std::min(k_end_, k0_ + (w + 1) * steps_per_prim_); ++k) {
          const Pose& q = fut.pose(k, i);
          a = a.cwiseMin(Vec2(q.x, q.y));
          b = b.cwiseMax(Vec2(q.x, q.y));
        }
        WindowCircle& c = windows_[static_cast<std::size_t>(w) * fut.count() + i];
        c.centre = 0.5 * (a + b);
        c.radius = 0.5 * (b - a).norm() + fut.footprints[i].radius;
      }
    }
  }

  OracleResult run() {
    OracleResult r;
    Node root;
    root.s = root_;
    nodes_.push_back(root);
    if (std::isinf(heuristic(root_))) return finish(r, OracleStatus::none, -1);
    open_.push({heuristic(root_), 0, 0});
    while (!open_.empty()) {
      const OpenItem it = open_.top();
      open_.pop();
      const Node n = nodes_[it.node];
      if (n.goal_steps > 0) return finish(r, OracleStatus::found, it.node);
      Bin& b = bins_[key(n.s, n.depth)];
      if (b.closed) continue;
      b.closed = true;
      if (expanded_ >= p_.max_expansions) return finish(r, OracleStatus::budget, -1);
      ++expanded_;
      expand(it.node);
    }
    return finish(r, OracleStatus::none, -1);
  }

 private:
  bool never_moves(int i) const {
    const Pose& p0 = fut_.pose(0, i);
    for (int k = 1; k < fut_.step_count; ++k) {
      const Pose& q = fut_.pose(k, i);
      if (q.x != p0.x || q.y != p0.y || q.theta != p0.theta) return false;
    }
    return true;
  }

  /// A lower bound of the time still to go from s, the larger of two: covering the distance
  /// still to go (the straight line, or the way around what never moves) accelerating from its
  /// speed to v_max; and making the progress toward the goal that the straight line needs while
  /// the heading turns toward it at w_max at most (heading error phi costs
  /// (phi - sin phi) / w_max, or (phi - 1) / w_max beyond pi/2, once the line is longer than
  /// v_max / w_max). Less half a step: the world's semi-implicit step runs ahead of the
  /// continuous motion. +inf where the goal cannot be reached.
  double heuristic(const DriveState& s) const {
    const Vec2 p(s.x, s.y);
    const Vec2 to_goal = task_.goal - p;
    const double line = to_goal.norm() - task_.goal_tolerance;
    double d = line;
    if (grid_) d = std::max(d, grid_->lower_bound(p));
    if (std::isinf(d)) return kInf;
    if (d <= 0.0) return 0.0;
    const double v = std::clamp(s.v, 0.0, lim_.v);
    const double d_acc = (lim_.v * lim_.v - v * v) / (2.0 * lim_.a);
    double t = d >= d_acc ? (lim_.v - v) / lim_.a + (d - d_acc) / lim_.v
                          : (std::sqrt(v * v + 2.0 * lim_.a * d) - v) / lim_.a;
    if (line >= lim_.v / lim_.w) {
      const double phi = std::abs(wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - s.theta));
      const double loss = phi <= 0.5 * kPi ? phi - std::sin(phi) : phi - 1.0;
      t = std::max(t, line / lim_.v + loss / lim_.w);
    }
    return std::max(0.0, t - 0.5 * dt_);
  }

  std::uint64_t key(const DriveState& s, int depth) const {
    const auto cell = [&](double x) {
      return static_cast<std::uint64_t>(std::clamp<long>(std::lround(std::floor(x / p_.cell)) + 32768, 0, 65535));
    };
    const int nh = std::max(1, p_.heading_bins);
    const double u = (wrap_angle(s.theta) + kPi) / (2.0 * kPi);
    const auto ih = static_cast<std::uint64_t>(std::clamp(static_cast<int>(u * nh), 0, nh - 1));
    const auto iv = static_cast<std::uint64_t>(std::clamp<long>(std::lround(s.v / v_step_), 0, 15));
    const auto iw = static_cast<std::uint64_t>(std::clamp<long>(std::lround((s.w + lim_.w) / w_step_), 0, 15));
    return cell(s.x) << 48 | cell(s.y) << 32 | ih << 22 | iv << 18 | iw << 14 |
           static_cast<std::uint64_t>(std::min(depth, 16383));
  }

  /// Does the footprint at s touch the edge of the free box?
  bool off_box(const DriveState& s) const {
    const Footprint& f = robot_.footprint;
    double xl, xh, yl, yh;
    if (f.circle || f.vertices.empty()) {
      xl = s.x - f.radius, xh = s.x + f.radius, yl = s.y - f.radius, yh = s.y + f.radius;
    } else {
      const double c = s.c, sn = s.s;
      xl = yl = kInf;
      xh = yh = -kInf;
      for (const Vec2& q : f.vertices) {
        const double x = s.x + c * q.x() - sn * q.y(), y = s.y + sn * q.x() + c * q.y();
        xl = std::min(xl, x), xh = std::max(xh, x), yl = std::min(yl, y), yh = std::max(yh, y);
      }
    }
    return xl < lo_.x() || yl < lo_.y() || xh > hi_.x() || yh > hi_.y();
  }

  void expand(int id) {
    const Node n = nodes_[id];
    const int step0 = k0_ + n.depth * steps_per_prim_;
    if (step0 >= k_end_) return;
    // Broad phase: what the robot may reach within a primitive, against each obstacle's
    // bounding circle over the primitive's window.
    const double reach = lim_.v * steps_per_prim_ * dt_ + r_robot_ + p_.margin + 1e-9;
    near_.clear();
    const std::size_t w = static_cast<std::size_t>(n.depth) * fut_.count();
    for (int i = 0; i < fut_.count(); ++i) {
      const WindowCircle& c = windows_[w + i];
      if ((c.centre - Vec2(n.s.x, n.s.y)).norm() <= reach + c.radius) near_.push_back(i);
    }
    const bool near_edge = bounded_ && (n.s.x - reach < lo_.x() || n.s.y - reach < lo_.y() ||
                                        n.s.x + reach > hi_.x() || n.s.y + reach > hi_.y());
    const double tol2 = task_.goal_tolerance * task_.goal_tolerance;
    for (std::size_t pi = 0; pi < prims_.size(); ++pi) {
      DriveState s = n.s;
      int j = 1;
      bool alive = true, goal = false;
      for (; j <= steps_per_prim_; ++j) {
        const int k = step0 + j;
        if (k > k_end_) {
          alive = false;
          break;
        }
        drive_step(s, prims_[pi], lim_, dt_);
        if (near_edge && off_box(s)) {
          alive = false;
          break;
        }
        const Pose rp{s.x, s.y, s.theta};
        for (int i : near_)
          if (footprints_overlap(robot_.footprint, rp, fut_.footprints[i], fut_.pose(k, i), p_.margin)) {
            alive = false;
            break;
          }
        if (!alive) break;
        const double dx = s.x - task_.goal.x(), dy = s.y - task_.goal.y();
        if (dx * dx + dy * dy <= tol2) {
          goal = true;
          break;
        }
      }
      if (!alive) continue;
      Node c;
      c.s = s;
      c.parent = id;
      c.depth = n.depth + 1;
      c.prim = static_cast<std::uint8_t>(pi);
      double f;
      if (goal) {
        c.goal_steps = j;
        f = (step0 + j - k0_) * dt_;
      } else {
        const double h = heuristic(s);
        if (std::isinf(h)) continue;
        f = (step0 + steps_per_prim_ - k0_) * dt_ + h;
        Bin& b = bins_[key(s, c.depth)];
        if (b.closed || b.best_f <= f) continue;
        b.best_f = f;
      }
      nodes_.push_back(c);
      open_.push({f, c.depth, static_cast<int>(nodes_.size()) - 1});
      ++generated_;
    }
  }

  /// The result: the plan replayed from the start by the primitives that lead to `goal_node`.
  OracleResult& finish(OracleResult& r, OracleStatus status, int goal_node) {
    r.status = status;
    r.expanded = expanded_;
    r.generated = generated_;
    if (status != OracleStatus::found) return r;
    std::vector<int> chain;
    for (int i = goal_node; nodes_[i].parent >= 0; i = nodes_[i].parent) chain.push_back(i);
    std::reverse(chain.begin(), chain.end());
    DriveState s = root_;
    r.states.push_back(s);
    const Twist* last = nullptr;
    for (int i : chain) {
      const Node& n = nodes_[i];
      last = &prims_[n.prim];
      const int steps = n.goal_steps > 0 ? n.goal_steps : steps_per_prim_;
      for (int j = 0; j < steps; ++j) {
        drive_step(s, *last, lim_, dt_);
        r.states.push_back(s);
        r.targets.push_back(*last);
      }
    }
    r.goal_step = static_cast<int>(r.states.size()) - 1;
    r.time_to_goal = r.goal_step * dt_;
    const int tail = static_cast<int>(std::lround(p_.tail_time / dt_));
    for (int j = 0; last && j < tail; ++j) {
      drive_step(s, *last, lim_, dt_);
      r.states.push_back(s);
      r.targets.push_back(*last);
    }
    return r;
  }

  const ObstacleFuture& fut_;
  const RobotModel& robot_;
  const Task& task_;
  const OracleParams& p_;
  Limits lim_;
  double dt_;
  int steps_per_prim_{1};
  int k0_{0}, k_end_{0};
  DriveState root_;
  std::vector<Twist> prims_;
  double v_step_{1.0}, w_step_{1.0};
  Vec2 lo_, hi_;
  bool bounded_{false};
  double r_robot_{0.0};
  std::optional<StaticDistance> grid_;
  std::vector<WindowCircle> windows_;

  std::vector<Node> nodes_;
  std::priority_queue<OpenItem, std::vector<OpenItem>, OpenOrder> open_;
  BinTable<Bin> bins_;
  std::vector<int> near_;
  std::int64_t expanded_{0}, generated_{0};
};

}  // namespace

OracleResult oracle_search(const ObstacleFuture& future, const RobotModel& robot, const Task& task,
                           const BodyState& start, const OracleParams& params) {
  return Search(future, robot, task, start, params).run();
}

}  // namespace ramp::planner
