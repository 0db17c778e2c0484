#include "planner/oracle/static_distance.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

namespace ramp::planner {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// Largest ratio of an 8-connected grid distance to the Euclidean one: sqrt(4 - 2 sqrt 2).
const double kOctileRatio = std::sqrt(4.0 - 2.0 * std::sqrt(2.0));

double point_segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double u = l2 > 0.0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + u * ab)).norm();
}

}  // namespace

double distance_to_footprint(const Vec2& p, const Footprint& f, const Pose& pose) {
  const Vec2 c(pose.x, pose.y);
  if (f.circle || f.vertices.empty()) return std::max(0.0, (p - c).norm() - f.radius);
  const double cs = std::cos(pose.theta), sn = std::sin(pose.theta);
  const std::size_t n = f.vertices.size();
  std::vector<Vec2> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& q = f.vertices[i];
    v[i] = c + Vec2(cs * q.x() - sn * q.y(), sn * q.x() + cs * q.y());
  }
  bool inside = true;
  double d = kInf;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = v[i];
    const Vec2& b = v[(i + 1) % n];
    const Vec2 e = b - a;
    if (e.x() * (p.y() - a.y()) - e.y() * (p.x() - a.x()) < 0.0) inside = false;  // right of a CCW edge
    d = std::min(d, point_segment_distance(p, a, b));
  }
  return inside ? 0.0 : d;
}

double inscribed_radius(const Footprint& f) {
  if (f.circle || f.vertices.empty()) return f.radius;
  double r = kInf;
  const std::size_t n = f.vertices.size();
  for (std::size_t i = 0; i < n; ++i)
    r = std::min(r, point_segment_distance(Vec2(0.0, 0.0), f.vertices[i], f.vertices[(i + 1) % n]));
  return r;
}

StaticDistance::StaticDistance(const std::vector<FixedObstacle>& fixed, const Vec2& lo, const Vec2& hi,
                               double inscribed, double margin, const Vec2& goal, double tol, double cell)
    : origin_(lo), cell_(cell) {
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
  const double half = 0.5 * cell, half_diag = half * std::sqrt(2.0);
  dist_.assign(static_cast<std::size_t>(nx_) * ny_, kInf);
  std::vector<char> blocked(dist_.size(), 0);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const int id = j * nx_ + i;
      const Vec2 c = origin_ + Vec2((i + 0.5) * cell, (j + 0.5) * cell);
      // Blocked only when every point of the cell is: no heading keeps the inscribed disc clear.
      bool b = c.x() + half < lo.x() + inscribed || c.x() - half > hi.x() - inscribed ||
               c.y() + half < lo.y() + inscribed || c.y() - half > hi.y() - inscribed;
      for (std::size_t k = 0; !b && k < fixed.size(); ++k)
        b = distance_to_footprint(c, fixed[k].footprint, fixed[k].pose) + half_diag < inscribed + margin;
      blocked[id] = b;
      if (b) continue;
      const Vec2 nearest(std::clamp(goal.x(), c.x() - half, c.x() + half), std::clamp(goal.y(), c.y() - half, c.y() + half));
      if ((nearest - goal).norm() <= tol) {
        dist_[id] = 0.0;
        open.emplace(0.0, id);
      }
    }
  }
  const double diag = cell * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [d, id] = open.top();
    open.pop();
    if (d > dist_[id]) continue;
    const int i = id % nx_, j = id / nx_;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const int nid = b * nx_ + a;
        if (blocked[nid]) continue;
        const double nd = d + (di != 0 && dj != 0 ? diag : cell);
        if (nd < dist_[nid]) {
          dist_[nid] = nd;
          open.emplace(nd, nid);
        }
      }
    }
  }
}

double StaticDistance::lower_bound(const Vec2& p) const {
  const int i = static_cast<int>(std::floor((p.x() - origin_.x()) / cell_));
  const int j = static_cast<int>(std::floor((p.y() - origin_.y()) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return 0.0;
  const double d = dist_[static_cast<std::size_t>(j) * nx_ + i];
  // A path of length L from p passes through cells joined by a grid path no longer than
  // L times the octile ratio plus a cell's diagonal at either end.
  return std::isinf(d) ? kInf : std::max(0.0, (d - 2.0 * std::sqrt(2.0) * cell_) / kOctileRatio);
}

}  // namespace ramp::planner
