#include "planner/genetic_operators.hpp"

#include <algorithm>
#include <cmath>

namespace ramp::planner {

const char* to_string(Operator op) {
  switch (op) {
    case Operator::insert: return "insert";
    case Operator::remove: return "delete";
    case Operator::change: return "change";
    case Operator::swap: return "swap";
    case Operator::crossover: return "crossover";
  }
  return "?";
}

namespace {

Vec2 random_point(const KnotBox& region, Rng& rng) {
  return Vec2(rng.uniform(region.lo.x(), region.hi.x()), rng.uniform(region.lo.y(), region.hi.y()));
}

/// Interior knot i (1..n-2) is valid against its neighbours.
bool fits(const Knots& k, std::size_t i, const KnotBox& region, double spacing) {
  if (!region.contains(k[i])) return false;
  return (k[i] - k[i - 1]).norm() >= spacing && (k[i + 1] - k[i]).norm() >= spacing;
}

}  // namespace

bool knots_valid(const Knots& k, const KnotBox& region, double min_spacing) {
  if (k.size() < 2) return false;
  for (std::size_t i = 1; i + 1 < k.size(); ++i)
    if (!fits(k, i, region, min_spacing)) return false;
  return true;
}

Knots random_path(const Vec2& start, const Vec2& goal, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  Knots k{start, goal};
  const int lo = std::max(0, p.initial_knots_min), hi = std::max(lo, p.initial_knots_max);
  const int want = lo + static_cast<int>(rng.below(static_cast<std::uint32_t>(hi - lo + 1)));
  for (int i = 0; i < want; ++i) {
    // Keep the knots in travel order: insert each before the goal.
    bool placed = false;
    for (int d = 0; d < p.max_draws && !placed; ++d) {
      k.insert(k.end() - 1, random_point(region, rng));
      if (fits(k, k.size() - 2, region, p.min_knot_spacing)) placed = true;
      else k.erase(k.end() - 2);
    }
  }
  return k;
}

bool insert_knot(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  if (static_cast<int>(k.size()) - 2 >= p.max_interior_knots) return false;
  for (int d = 0; d < p.max_draws; ++d) {
    // A point near a random place of a random segment, off to one side by insert_sigma.
    const std::size_t at = 1 + rng.below(static_cast<std::uint32_t>(k.size() - 1));  // before knot `at`
    const Vec2 a = k[at - 1], b = k[at];
    Vec2 q = a + rng.uniform() * (b - a);
    if (p.insert_sigma > 0.0) q += p.insert_sigma * Vec2(rng.normal(), rng.normal());
    else q = random_point(region, rng);
    k.insert(k.begin() + at, region.clamp(q));
    if (fits(k, at, region, p.min_knot_spacing)) return true;
    k.erase(k.begin() + at);
  }
  return false;
}

bool remove_knot(Knots& k, const KnotBox&, const ModifyParams& p, Rng& rng) {
  if (k.size() < 3) return false;
  for (int d = 0; d < p.max_draws; ++d) {
    const std::size_t at = 1 + rng.below(static_cast<std::uint32_t>(k.size() - 2));
    // Removing a knot joins its neighbours: they must still be far enough apart (unless one
    // of them is the start or goal and the other too: a direct path is always allowed).
    const bool ends = at == 1 && at + 1 == k.size() - 1;
    if (ends || (k[at + 1] - k[at - 1]).norm() >= p.min_knot_spacing) {
      k.erase(k.begin() + at);
      return true;
    }
  }
  return false;
}

bool change_knot(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  if (k.size() < 3) return false;
  const std::size_t at = 1 + rng.below(static_cast<std::uint32_t>(k.size() - 2));
  const Vec2 old = k[at];
  for (int d = 0; d < p.max_draws; ++d) {
    Vec2 c = old + p.change_sigma * Vec2(rng.normal(), rng.normal());
    c = region.clamp(c);
    k[at] = c;
    if (fits(k, at, region, p.min_knot_spacing)) return true;
  }
  k[at] = old;
  return false;
}

bool swap_knots(Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  const std::size_t n = k.size() - 2;  // interior knots
  if (k.size() < 4) return false;
  for (int d = 0; d < p.max_draws; ++d) {
    const std::size_t i = 1 + rng.below(static_cast<std::uint32_t>(n));
    std::size_t j = 1 + rng.below(static_cast<std::uint32_t>(n - 1));
    if (j >= i) ++j;  // a different knot, drawn once
    std::swap(k[i], k[j]);
    if (fits(k, i, region, p.min_knot_spacing) && fits(k, j, region, p.min_knot_spacing)) return true;
    std::swap(k[i], k[j]);
  }
  return false;
}

bool crossover(const Knots& a, const Knots& b, Knots& child, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  if (a.size() < 2 || b.size() < 2) return false;
  for (int d = 0; d < p.max_draws; ++d) {
    // Keep a[0..i] and append b[j..]: i in [0, |a|-2], j in [1, |b|-1].
    const std::size_t i = rng.below(static_cast<std::uint32_t>(a.size() - 1));
    const std::size_t j = 1 + rng.below(static_cast<std::uint32_t>(b.size() - 1));
    child.assign(a.begin(), a.begin() + i + 1);
    child.insert(child.end(), b.begin() + j, b.end());
    if (static_cast<int>(child.size()) - 2 <= p.max_interior_knots && knots_valid(child, region, p.min_knot_spacing) &&
        child != a && child != b)
      return true;
  }
  return false;
}

bool apply(Operator op, Knots& k, const KnotBox& region, const ModifyParams& p, Rng& rng) {
  switch (op) {
    case Operator::insert: return insert_knot(k, region, p, rng);
    case Operator::remove: return remove_knot(k, region, p, rng);
    case Operator::change: return change_knot(k, region, p, rng);
    case Operator::swap: return swap_knots(k, region, p, rng);
    case Operator::crossover: return false;
  }
  return false;
}

}  // namespace ramp::planner
