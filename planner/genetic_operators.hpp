#pragma once
// The genetic operators of RAMP (paper Sec. III-D2) on holonomic paths, given as knot lists
// K0 (start) ... Kn (goal). Start and goal are never changed; interior knots stay inside the
// planning region and at least `min_spacing` from their neighbours. Every operator makes a
// bounded number of random draws and reports false when it could not make a valid change.

#include <vector>

#include "planner/rng.hpp"
#include "planner/types.hpp"

namespace ramp::planner {

struct ModifyParams {
  double min_knot_spacing{0.33};  ///< consecutive knots at least this far apart [m]
  int max_interior_knots{5};      ///< most knots between start and goal
  int initial_knots_min{1};       ///< random initial paths: fewest interior knots
  int initial_knots_max{3};       ///< random initial paths: most interior knots
  double change_sigma{0.5};       ///< std dev of a `change` move of a knot [m]
  double insert_sigma{0.75};      ///< std dev of an inserted knot about a point of the segment it splits; 0: anywhere in the region [m]
  int max_draws{8};               ///< random draws an operator may make before giving up
  int children_per_cycle{3};      ///< new trajectories made per planning cycle (at least, with a time budget)
  /// `--realtime` and the bridge: keep making children until this much of a planning cycle is
  /// spent (anytime); 0: children_per_cycle only. Lockstep runs count children only [ms].
  double time_budget_ms{0.0};
};

enum class Operator { insert, remove, change, swap, crossover };
constexpr int kOperatorCount = 5;
const char* to_string(Operator op);

using Knots = std::vector<Vec2>;

/// Where interior knots may be: the box [lo, hi] (a Vec2 (w, h) is the region [0,w]x[0,h]).
struct KnotBox {
  Vec2 lo{0.0, 0.0}, hi{0.0, 0.0};
  KnotBox(const Vec2& size) : hi(size) {}  // NOLINT: implicit, a region [0,w]x[0,h]
  KnotBox(const Vec2& lo_, const Vec2& hi_) : lo(lo_), hi(hi_) {}
  bool contains(const Vec2& p) const {
    return p.x() >= lo.x() && p.y() >= lo.y() && p.x() <= hi.x() && p.y() <= hi.y();
  }
  Vec2 clamp(const Vec2& p) const { return p.cwiseMax(lo).cwiseMin(hi); }
};

/// Is every interior knot inside the box and every consecutive pair >= min_spacing apart
/// (a pair that includes the start or the goal only needs to be distinct from it by that much
/// if it is an interior knot)?
bool knots_valid(const Knots& k, const KnotBox& region, double min_spacing);

/// A random path from start to goal with initial_knots_min..max interior knots.
Knots random_path(const Vec2& start, const Vec2& goal, const KnotBox& region, const ModifyParams& p, Rng& rng);

/// Insert one knot into a random segment: near a random point of it (insert_sigma), or
/// anywhere in the region when insert_sigma is 0.
bool insert_knot(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng);
/// Remove one random interior knot.
bool remove_knot(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng);
/// Move one random interior knot by a normal step of change_sigma.
bool change_knot(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng);
/// Swap two random interior knots.
bool swap_knots(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng);
/// Single-point crossover: the first part of a (up to a random cut) and the rest of b.
/// Both must share start and goal. The child goes to `child`.
bool crossover(const Knots& a, const Knots& b, Knots& child, const KnotBox& region, const ModifyParams& p, Rng& rng);

/// Apply a unary operator (not crossover).
bool apply(Operator op, Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng);

}  // namespace ramp::planner
