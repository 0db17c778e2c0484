#include "sim/scenario/generators/reachability.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "sim/scenario/footprint_geometry.hpp"

namespace ramp::sim::gen {

std::string Reach::why() const {
  if (!start_free) return "the robot's start touches a static obstacle or a wall";
  if (!goal_free) return "the robot's goal touches a static obstacle or a wall";
  if (!reachable) return "static obstacles and walls leave no way from the start to the goal";
  return "";
}

Reach reach(const Scenario& s, double cell, double margin) {
  const double w = s.world.size[0], h = s.world.size[1];
  const double r = s.robot.shape.footprint().radius + margin;
  std::vector<PlacedFootprint> statics;
  for (const ObstacleSpec& o : s.obstacles)
    if (o.is_static) statics.push_back(place(o.shape, o.start));
  const auto free_at = [&](const Vec2& p) {
    if (s.world.walls && (p.x() < r || p.x() > w - r || p.y() < r || p.y() > h - r)) return false;
    for (const auto& f : statics)
      if (distance(f, p) <= r) return false;
    return true;
  };

  // Cells of the region, centres at ((i + 1/2) cell, (j + 1/2) cell); blocked cells rasterised
  // obstacle by obstacle within each one's bounds.
  const int nx = std::max(1, static_cast<int>(std::ceil(w / cell))), ny = std::max(1, static_cast<int>(std::ceil(h / cell)));
  const auto centre = [&](int i, int j) { return Vec2((i + 0.5) * w / nx, (j + 0.5) * h / ny); };
  std::vector<char> blocked(static_cast<std::size_t>(nx) * ny, 0);
  const auto at = [&](int i, int j) -> char& { return blocked[static_cast<std::size_t>(j) * nx + i]; };
  if (s.world.walls)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const Vec2 c = centre(i, j);
        if (c.x() < r || c.x() > w - r || c.y() < r || c.y() > h - r) at(i, j) = 1;
      }
  for (const auto& f : statics) {
    const Bounds b = bounds(f);
    const int i0 = std::max(0, static_cast<int>(std::floor((b.x0 - r) / w * nx)));
    const int i1 = std::min(nx - 1, static_cast<int>(std::floor((b.x1 + r) / w * nx)));
    const int j0 = std::max(0, static_cast<int>(std::floor((b.y0 - r) / h * ny)));
    const int j1 = std::min(ny - 1, static_cast<int>(std::floor((b.y1 + r) / h * ny)));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
        if (!at(i, j) && distance(f, centre(i, j)) <= r) at(i, j) = 1;
  }

  Reach out;
  const Vec2 start(s.robot.start.x, s.robot.start.y);
  out.start_free = free_at(start);
  out.goal_free = free_at(s.robot.goal);
  if (!out.start_free || !out.goal_free) return out;
  const auto cell_of = [&](const Vec2& p) {
    return std::pair<int, int>{std::clamp(static_cast<int>(p.x() / w * nx), 0, nx - 1),
                               std::clamp(static_cast<int>(p.y() / h * ny), 0, ny - 1)};
  };
  // The start's and goal's own cells count as free: their centres may lie nearer a wall.
  const auto [si, sj] = cell_of(start);
  const auto [gi, gj] = cell_of(s.robot.goal);
  at(si, sj) = 0;
  at(gi, gj) = 0;
  std::deque<std::pair<int, int>> queue{{si, sj}};
  at(si, sj) = 2;  // reached
  while (!queue.empty()) {
    const auto [i, j] = queue.front();
    queue.pop_front();
    if (i == gi && j == gj) {
      out.reachable = true;
      break;
    }
    const int di[] = {1, -1, 0, 0}, dj[] = {0, 0, 1, -1};
    for (int k = 0; k < 4; ++k) {
      const int a = i + di[k], b = j + dj[k];
      if (a < 0 || b < 0 || a >= nx || b >= ny || at(a, b)) continue;
      at(a, b) = 2;
      queue.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace ramp::sim::gen
