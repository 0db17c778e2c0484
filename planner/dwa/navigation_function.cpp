#include "planner/dwa/navigation_function.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <utility>

#include "planner/footprint_overlap.hpp"

namespace ramp::planner {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kSearchCells = 10;  ///< a robot in a blocked cell starts from a free one this near [cells]
}  // namespace

void NavigationFunction::build(const Vec2& lo, const Vec2& hi, double res, const Vec2& goal,
                               const std::vector<StandingObstacle>& obstacles, double robot_radius, double margin,
                               bool exact) {
  lo_ = lo;
  res_ = res;
  goal_ = goal;
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / res)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / res)));
  blocked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  Footprint disc;
  disc.circle = true;
  disc.radius = robot_radius;
  for (const StandingObstacle& o : obstacles) {
    const double reach = o.footprint.radius + robot_radius + margin;
    const int i0 = std::max(0, static_cast<int>(std::floor((o.pose.x - reach - lo.x()) / res)));
    const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((o.pose.x + reach - lo.x()) / res)));
    const int j0 = std::max(0, static_cast<int>(std::floor((o.pose.y - reach - lo.y()) / res)));
    const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((o.pose.y + reach - lo.y()) / res)));
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const int k = j * nx_ + i;
        if (blocked_[k]) continue;
        const Vec2 c = centre(k);
        const Pose at{c.x(), c.y(), 0.0};
        const bool hit = exact ? footprints_overlap(disc, at, o.footprint, o.pose, margin)
                               : circles_overlap(at, robot_radius, o.pose, o.footprint.radius, margin);
        if (hit) blocked_[k] = 1;
      }
    }
  }
  const int g = cell(goal);
  valid_ = g >= 0 && !blocked_[g];
  cost_.assign(blocked_.size(), kInf);
  if (valid_) wavefront(g);
}

void NavigationFunction::wavefront(int goal_cell) {
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  cost_[goal_cell] = 0.0;
  open.push({0.0, goal_cell});
  const double diag = res_ * std::sqrt(2.0);
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (c > cost_[k]) continue;
    const int i = k % nx_, j = k / nx_;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        if (di == 0 && dj == 0) continue;
        const int ni = i + di, nj = j + dj;
        if (ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_) continue;
        const int n = nj * nx_ + ni;
        if (blocked_[n]) continue;
        // no corner cutting: a diagonal step needs both cells beside it free
        if (di != 0 && dj != 0 && (blocked_[j * nx_ + ni] || blocked_[nj * nx_ + i])) continue;
        const double nc = c + (di != 0 && dj != 0 ? diag : res_);
        if (nc < cost_[n]) {
          cost_[n] = nc;
          open.push({nc, n});
        }
      }
    }
  }
}

int NavigationFunction::cell(const Vec2& p) const {
  const double fx = std::floor((p.x() - lo_.x()) / res_), fy = std::floor((p.y() - lo_.y()) / res_);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < nx_ && fy < ny_)) return -1;
  return static_cast<int>(fy) * nx_ + static_cast<int>(fx);
}

Vec2 NavigationFunction::centre(int k) const {
  return lo_ + res_ * Vec2((k % nx_) + 0.5, (k / nx_) + 0.5);
}

bool NavigationFunction::free_at(const Vec2& p) const {
  const int k = cell(p);
  return k >= 0 && !blocked_[k];
}

bool NavigationFunction::line_free(const Vec2& a, const Vec2& b) const {
  const double len = (b - a).norm();
  const int n = std::max(1, static_cast<int>(std::ceil(len / (0.5 * res_))));
  for (int s = 0; s <= n; ++s)
    if (!free_at(a + (b - a) * (static_cast<double>(s) / n))) return false;
  return true;
}

double NavigationFunction::cost(const Vec2& p) const {
  const int k = cell(p);
  return k < 0 ? kInf : cost_[k];
}

bool NavigationFunction::target(const Vec2& from, Vec2& out) const {
  if (!valid_) return false;
  int s = cell(from);
  Vec2 origin = from;
  if (s < 0 || !std::isfinite(cost_[s])) {
    // in a blocked cell (inside an obstacle's grown footprint) or outside: the nearest free
    // cell that leads to the goal, the cheaper of equals
    const int ci = static_cast<int>(std::floor((from.x() - lo_.x()) / res_));
    const int cj = static_cast<int>(std::floor((from.y() - lo_.y()) / res_));
    int best = -1;
    double best_d = kInf;
    for (int j = std::max(0, cj - kSearchCells); j <= std::min(ny_ - 1, cj + kSearchCells); ++j) {
      for (int i = std::max(0, ci - kSearchCells); i <= std::min(nx_ - 1, ci + kSearchCells); ++i) {
        const int k = j * nx_ + i;
        if (!std::isfinite(cost_[k])) continue;
        const double d = (centre(k) - from).norm();
        if (d < best_d - 1e-12 || (d < best_d + 1e-12 && best >= 0 && cost_[k] < cost_[best])) {
          best = k;
          best_d = d;
        }
      }
    }
    if (best < 0) return false;
    s = best;
    origin = centre(s);
  }
  if (line_free(origin, goal_)) {
    out = goal_;
    return true;
  }
  out = origin;
  for (int c = s; cost_[c] > 0.0;) {
    int next = -1;
    const int i = c % nx_, j = c / nx_;
    for (int dj = -1; dj <= 1; ++dj) {
      for (int di = -1; di <= 1; ++di) {
        const int ni = i + di, nj = j + dj;
        if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_) continue;
        const int n = nj * nx_ + ni;
        if (cost_[n] < (next < 0 ? cost_[c] : cost_[next])) next = n;
      }
    }
    if (next < 0) break;
    c = next;
    if (!line_free(origin, centre(c))) break;
    out = centre(c);
  }
  return true;
}

}  // namespace ramp::planner
