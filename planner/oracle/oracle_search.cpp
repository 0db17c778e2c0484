#include "planner/oracle/oracle_search.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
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

/// A bin's entry: the lowest f put on the open list in it; -inf once a node of it was expanded.
struct Bin {
  double best_f{kInf};
  bool closed() const { return best_f == -kInf; }
};

/// Step j of a primitive in the frame of its start pose: where it is, how far it turned (and
/// that angle's cosine and sine), its speeds.
struct PrimStep {
  double x, y, theta, c, s, v, w;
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
    const int nh = std::clamp(p.heading_bins, 1, 1023);
    for (int i = 0; i < nh; ++i) {
      const double a = -kPi + (i + 0.5) * 2.0 * kPi / nh;
      bin_dirs_.emplace_back(std::cos(a), std::sin(a));
    }
    if (bounded_) {
      std::vector<FixedObstacle> fixed;
      for (int i = 0; i < fut.count(); ++i)
        if (never_moves(i)) fixed.push_back({fut.footprints[i], fut.pose(0, i)});
      grid_.emplace(fixed, lo_, hi_, inscribed_radius(robot.footprint), p.margin, task.goal, task.goal_tolerance,
                    p.grid_cell);
    }
    // How far anything moves in a step, for skipping steps that cannot bring a contact.
    robot_step_ = std::max(lim_.v, std::abs(start.v)) * dt_ * (1.0 + 1e-9) + 1e-12;
    obstacle_step_.assign(fut.count(), 0.0);
    for (int k = 1; k < fut.step_count; ++k)
      for (int i = 0; i < fut.count(); ++i) {
        const Pose &a = fut.pose(k - 1, i), &b = fut.pose(k, i);
        obstacle_step_[i] = std::max(obstacle_step_[i], std::hypot(b.x - a.x, b.y - a.y) * (1.0 + 1e-9) + 1e-12);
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
      if (b.closed()) continue;
      b.best_f = -kInf;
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

  /// The bin of s: its position along and across its heading bin's direction (finer along:
  /// how far a state has come decides what it can still pass in time), heading, speed and
  /// turn-rate levels, primitive index.
  std::uint64_t key(const DriveState& s, int depth) const {
    const int nh = static_cast<int>(bin_dirs_.size());
    const double u = (wrap_angle(s.theta) + kPi) / (2.0 * kPi);
    const int ih = std::clamp(static_cast<int>(u * nh), 0, nh - 1);
    const Vec2& d = bin_dirs_[ih];
    const auto cell = [](double x, double size) {
      return static_cast<std::uint64_t>(std::clamp<long>(std::lround(std::floor(x / size)) + 32768, 0, 65535));
    };
    const auto iv = static_cast<std::uint64_t>(std::clamp<long>(std::lround(s.v / v_step_), 0, 15));
    const auto iw = static_cast<std::uint64_t>(std::clamp<long>(std::lround((s.w + lim_.w) / w_step_), 0, 15));
    return cell(s.x * d.x() + s.y * d.y(), p_.along_cell) << 48 | cell(s.y * d.x() - s.x * d.y(), p_.cell) << 32 |
           static_cast<std::uint64_t>(ih) << 22 | iv << 18 | iw << 14 | static_cast<std::uint64_t>(std::min(depth, 16383));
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

  /// The steps of every primitive from the speeds (v0, w0), in the frame of their start pose:
  /// table[p * steps_per_prim + j] is step j + 1 of primitive p. Made once per speed pair.
  const std::vector<PrimStep>& table(double v0, double w0) {
    const auto bits = [](double x) {
      std::uint64_t u;
      std::memcpy(&u, &x, sizeof u);
      return u;
    };
    auto [it, fresh] = tables_.try_emplace({bits(v0), bits(w0)});
    if (fresh) {
      std::vector<PrimStep>& t = it->second;
      t.reserve(prims_.size() * steps_per_prim_);
      for (const Twist& target : prims_) {
        DriveState s = drive_state(Pose{}, v0, w0);
        for (int j = 0; j < steps_per_prim_; ++j) {
          drive_step(s, target, lim_, dt_);
          t.push_back({s.x, s.y, s.theta, s.c, s.s, s.v, s.w});
        }
      }
    }
    return it->second;
  }

  /// The state a step of a primitive (q) leads to from n.
  static DriveState at(const DriveState& n, const PrimStep& q) {
    DriveState s;
    s.x = n.x + n.c * q.x - n.s * q.y;
    s.y = n.y + n.s * q.x + n.c * q.y;
    s.theta = n.theta + q.theta;
    s.c = n.c * q.c - n.s * q.s;
    s.s = n.s * q.c + n.c * q.s;
    s.v = q.v;
    s.w = q.w;
    return s;
  }

  /// Follow primitive `pi` from n, starting step0: the steps it takes until it touches
  /// something (0), reaches the goal (that step, goal set) or ends (steps_per_prim). Steps are
  /// skipped where no contact, edge or goal can come sooner: a gap shrinks per step by at most
  /// the robot's and the obstacle's largest step (conservative advancement on circumcircles).
  int follow(const DriveState& n, const std::vector<PrimStep>& tab, std::size_t pi, int step0, bool& goal,
             DriveState& out) const {
    goal = false;
    const PrimStep* q = tab.data() + pi * steps_per_prim_;
    const double tol = task_.goal_tolerance;
    int j = 1;
    while (true) {
      const int k = step0 + j;
      if (k > k_end_) return 0;
      out = at(n, q[j - 1]);
      int skip = steps_per_prim_;  // steps after j that are certainly clear
      if (bounded_) {
        const double e = std::min({out.x - lo_.x(), out.y - lo_.y(), hi_.x() - out.x, hi_.y() - out.y}) - r_robot_;
        if (e < 0.0) {
          if (off_box(out)) return 0;
          skip = 0;
        } else {
          skip = std::min(skip, static_cast<int>(e / robot_step_));
        }
      }
      for (int i : near_) {
        const Pose& o = fut_.pose(k, i);
        const double gap = std::hypot(out.x - o.x, out.y - o.y) - r_robot_ - fut_.footprints[i].radius - p_.margin;
        if (gap < 0.0) {
          if (footprints_overlap(robot_.footprint, {out.x, out.y, out.theta}, fut_.footprints[i], o, p_.margin))
            return 0;
          skip = 0;
        } else {
          skip = std::min(skip, static_cast<int>(gap / (robot_step_ + obstacle_step_[i])));
        }
      }
      const double g = std::hypot(out.x - task_.goal.x(), out.y - task_.goal.y()) - tol;
      if (g <= 0.0) {
        goal = true;
        return j;
      }
      skip = std::min(skip, static_cast<int>(std::ceil(g / robot_step_)) - 1);
      if (j == steps_per_prim_) return j;
      j = std::min(steps_per_prim_, j + 1 + std::max(0, skip));
    }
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
    const std::vector<PrimStep>& tab = table(n.s.v, n.s.w);
    for (std::size_t pi = 0; pi < prims_.size(); ++pi) {
      bool goal = false;
      DriveState s;
      const int j = follow(n.s, tab, pi, step0, goal, s);
      if (j == 0) continue;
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
        if (b.best_f <= f) continue;  // closed, or as good already on the open list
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
      const PrimStep* q = table(s.v, s.w).data() + n.prim * steps_per_prim_;
      const int steps = n.goal_steps > 0 ? n.goal_steps : steps_per_prim_;
      const DriveState from = s;
      for (int j = 0; j < steps; ++j) {
        s = at(from, q[j]);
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
  std::vector<Vec2> bin_dirs_;  ///< centre direction of each heading bin
  double robot_step_{0.0};              ///< largest distance the robot's centre moves in a step [m]
  std::vector<double> obstacle_step_;   ///< per obstacle, the largest distance its centre moves in a step [m]
  std::map<std::pair<std::uint64_t, std::uint64_t>, std::vector<PrimStep>> tables_;  ///< by the bits of (v0, w0)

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
