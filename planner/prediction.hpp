#pragma once
// Obstacle trajectory prediction (paper Sec. III-C3): from the last sensed forward speed v
// and turn rate w, one of three motions until the next sensing cycle updates it:
//   translation     |v| >= v_eps, |w| <  w_eps   straight line along the heading
//   global rotation |v| >= v_eps, |w| >= w_eps   arc of radius v / w
//   standing        |v| <  v_eps                 the position stays (self-rotation keeps it)
// With turn_time > 0 a global rotation becomes a translation along the heading it has reached
// turn_time after the sensing. Given the box its centre can be in (the world's edges, less the
// body's size: centre_box), the predicted centre stays in it: an obstacle driving into an edge
// slides along it, as a body pushed into a wall does.

#include <cmath>
#include <limits>
#include <vector>

#include "planner/types.hpp"

namespace ramp::planner {

struct PredictionParams {
  double v_eps{0.01};   ///< below this speed an obstacle is predicted to stand [m/s]
  double w_eps{0.1};    ///< below this turn rate a moving obstacle is predicted to go straight [rad/s]
  double horizon{5.0};  ///< predictions are trusted this far past the sensing time [s]
  /// A global rotation is predicted on its arc for this long past the sensing time, then straight
  /// along the heading reached (a turn rate sensed now says more of the next second than of the
  /// next five); 0: on the arc over the whole horizon, as the paper [s].
  double turn_time{0.0};
  /// Keep predicted centres inside the world's edges (centre_box), as a body pushed into an edge
  /// slides along it; false: the motion above wherever it leads, as the paper.
  bool edges{false};
};

/// Where a body's centre can be [m].
struct CentreBox {
  Vec2 lo{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  Vec2 hi{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
};

/// The box a body of `footprint` can have its centre in when the world's edges lie `margin`
/// outside the region [0, w] x [0, h] (0: walls on its border; infinite: no edges): the edges
/// less the footprint's smallest distance from its centre to its outline.
CentreBox centre_box(const Vec2& region, double margin, const Footprint& footprint);

class Prediction {
 public:
  enum class Motion { standing, translation, rotation };

  Prediction() = default;
  /// With params.edges, the predicted centre kept inside `box`.
  Prediction(const BodyState& sensed, const PredictionParams& params, const CentreBox& box = {});

  /// Predicted pose at time t (t before the sensing time returns the sensed pose).
  Pose at(double t) const;
  /// The position of at(t) alone, the same numbers (no heading: no angle wrapping) [m].
  Vec2 centre_at(double t) const;
  Motion motion() const { return motion_; }
  /// Time of the sensing it was made from [s].
  double sensed_at() const { return t0_; }
  /// Last time the prediction is trusted [s].
  double until() const { return t0_ + horizon_; }
  /// Speed of the predicted centre (0 standing) [m/s]: it moves at most this far per second.
  double speed() const { return motion_ == Motion::standing ? 0.0 : std::abs(v_); }

 private:
  Motion motion_{Motion::standing};
  double t0_{0.0}, x0_{0.0}, y0_{0.0}, th0_{0.0}, v_{0.0}, w_{0.0}, horizon_{0.0};
  double turn_time_{0.0};  ///< > 0: the arc ends this long after t0_ [s]
  CentreBox box_;
  /// c kept in box_ (a projection: it moves no faster than c does).
  Vec2 confined(const Vec2& c) const { return c.cwiseMax(box_.lo).cwiseMin(box_.hi); }
};

/// Predicted centres from t to t + horizon every `step` [s], for drawing.
std::vector<Vec2> predicted_centres(const Prediction& p, double t, double horizon, double step);

}  // namespace ramp::planner
