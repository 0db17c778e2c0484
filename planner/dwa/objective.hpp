#pragma once
// The objective of the dynamic window approach (Fox, Burgard and Thrun 1997, Sec. 3.3):
//   G(v, w) = sigma(alpha heading(v, w) + beta dist(v, w) + gamma velocity(v, w))
// over the admissible velocities of the window, each term normalised by its sum over them (so
// each sums to 1: a term that barely varies across the window barely counts), and sigma a
// smoothing of the weighted sum over the grid in which inadmissible neighbours count as 0 (which
// keeps the choice away from them: more side clearance).

#include <vector>

#include "planner/types.hpp"

namespace ramp::planner {

/// One sampled velocity of the window and its terms.
struct WindowCandidate {
  Twist c;
  bool admissible{false};
  bool clear{false};     ///< no collision predicted on its rollout over the horizon
  double heading{0.0};   ///< 1 - |angle to the target| / pi at the predicted pose, in [0, 1]
  double dist{0.0};      ///< clearance to the closest obstacle on the arc, capped [m], >= 0
  double velocity{0.0};  ///< forward speed as a fraction of the range, in [0, 1]
  double score{0.0};     ///< G (0 when not admissible), set by score_window()
};

struct ObjectiveWeights {
  double heading{1.0};   ///< alpha
  double dist{1.0};      ///< beta
  double velocity{1.0};  ///< gamma
  int smoothing{1};      ///< half-width of sigma's kernel [cells]; 0: none
};

/// Sets every candidate's score on the grid of nv speeds by nw turn rates (index i * nw + j for
/// the i-th speed and j-th turn rate) and returns the index of the admissible one with the
/// largest, the first of equals; -1 when none is admissible. `scratch` keeps storage.
int score_window(std::vector<WindowCandidate>& grid, int nv, int nw, const ObjectiveWeights& w,
                 std::vector<double>& scratch);

}  // namespace ramp::planner
