#include "planner/dwa/objective.hpp"

#include <cstdlib>

namespace ramp::planner {

namespace {

/// 1 / sum over the admissible candidates of term(c); 0 when the sum is 0 (the term then
/// counts for nothing).
template <class Term>
double inverse_sum(const std::vector<WindowCandidate>& grid, Term term) {
  double s = 0.0;
  for (const WindowCandidate& c : grid)
    if (c.admissible) s += term(c);
  return s > 0.0 ? 1.0 / s : 0.0;
}

}  // namespace

int score_window(std::vector<WindowCandidate>& grid, int nv, int nw, const ObjectiveWeights& w,
                 std::vector<double>& scratch) {
  const double kh = w.heading * inverse_sum(grid, [](const WindowCandidate& c) { return c.heading; });
  const double kd = w.dist * inverse_sum(grid, [](const WindowCandidate& c) { return c.dist; });
  const double kv = w.velocity * inverse_sum(grid, [](const WindowCandidate& c) { return c.velocity; });
  scratch.assign(grid.size(), 0.0);
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const WindowCandidate& c = grid[k];
    if (c.admissible) scratch[k] = kh * c.heading + kd * c.dist + kv * c.velocity;
  }
  // sigma: weights (r + 1 - |di|)(r + 1 - |dj|) over the neighbours inside the grid.
  const int r = w.smoothing;
  int best = -1;
  for (int i = 0; i < nv; ++i) {
    for (int j = 0; j < nw; ++j) {
      const int k = i * nw + j;
      WindowCandidate& c = grid[static_cast<std::size_t>(k)];
      if (!c.admissible) {
        c.score = 0.0;
        continue;
      }
      double sum = 0.0, weight = 0.0;
      for (int di = -r; di <= r; ++di) {
        if (i + di < 0 || i + di >= nv) continue;
        for (int dj = -r; dj <= r; ++dj) {
          if (j + dj < 0 || j + dj >= nw) continue;
          const double kw = static_cast<double>((r + 1 - std::abs(di)) * (r + 1 - std::abs(dj)));
          sum += kw * scratch[static_cast<std::size_t>((i + di) * nw + j + dj)];
          weight += kw;
        }
      }
      c.score = sum / weight;
      if (best < 0 || c.score > grid[static_cast<std::size_t>(best)].score) best = k;
    }
  }
  return best;
}

}  // namespace ramp::planner
