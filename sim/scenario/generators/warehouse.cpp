// warehouse: walled, rows of racks (static boxes, some with gaps) between parallel aisles, a
// cross aisle at each end; the robot goes from the cross aisle at one end to the other, carts
// drive up and down the aisles.

#include <algorithm>
#include <cmath>

#include "sim/scenario/generators/families.hpp"

namespace ramp::sim::gen {

struct WarehouseKnobs {
  int aisles{3};             ///< aisles between the racks
  double aisle_width{1.4};   ///< [m]
  double length{12.0};       ///< the aisles' length with both cross aisles [m]
  int carts{3};              ///< carts driving up and down the aisles
  double speed{0.3};         ///< the carts' speed [m/s]
};

constexpr double kRackDepth = 0.8;   ///< [m]
constexpr double kCrossAisle = 1.6;  ///< width of the cross aisle at each end [m]

}  // namespace ramp::sim::gen

namespace ramp::sim::format {

template <>
struct Table<gen::WarehouseKnobs> {
  static constexpr const char* name = "warehouse";
  static constexpr const char* what = "the knobs of warehouse";
  template <class F>
  static void keys(gen::WarehouseKnobs& k, F&& f) {
    f(Key("aisles", "", "aisles, with a row of racks (0.8 m deep) between each two").between(1, 6), k.aisles);
    f(Key("aisle_width", "m", "width of each aisle").between(0.8, 3.0), k.aisle_width);
    f(Key("length", "m", "the world's length: the aisles and a 1.6 m cross aisle at each end").between(6.0, 30.0),
      k.length);
    f(Key("carts", "", "carts (0.6 m x 0.4 m boxes) driving up and down the aisles").between(0, 12), k.carts);
    f(Key("speed", "m/s", "the carts' speed").between(0.05, 1.0), k.speed);
  }
};

}  // namespace ramp::sim::format

namespace ramp::sim::gen {
namespace {

double aisle_centre(const WarehouseKnobs& k, int a) { return snap(a * (k.aisle_width + kRackDepth) + k.aisle_width / 2); }

bool draw(const WarehouseKnobs& k, Draft& d, std::string& why) {
  Scenario& s = d.s;
  const double height = snap(k.aisles * k.aisle_width + (k.aisles - 1) * kRackDepth);
  s.world.size = {k.length, height};
  s.world.walls = true;
  s.robot.start = {0.6, aisle_centre(k, d.draw_int(0, k.aisles - 1)), 0.0};
  s.robot.goal = Vec2(k.length - 0.6, aisle_centre(k, d.draw_int(0, k.aisles - 1)));
  s.duration = duration_for(s) + std::ceil(4.0 * height / s.robot.limits.v);
  d.place_robot();

  // Racks: from one cross aisle to the other, cut by up to two gaps of 1 m.
  const double x0 = kCrossAisle, x1 = k.length - kCrossAisle;
  for (int r = 1; r < k.aisles; ++r) {
    const double y = snap(r * (k.aisle_width + kRackDepth) - kRackDepth / 2);
    std::vector<double> gaps;  // each [g, g + 1]
    for (int n = d.draw_int(0, 2); n > 0; --n) gaps.push_back(d.draw(x0 + 0.5, x1 - 1.5));
    std::sort(gaps.begin(), gaps.end());
    double a = x0;
    for (std::size_t i = 0; i <= gaps.size(); ++i) {
      const double b = i < gaps.size() ? gaps[i] : x1;
      if (b - a >= 0.5) {
        Shape rack;
        rack.kind = Shape::Kind::box;
        rack.box = {snap(b - a), kRackDepth};
        d.add("rack", rack, Pose{snap((a + b) / 2), y, 0.0}, true);
      }
      if (i < gaps.size()) a = std::max(a, gaps[i] + 1.0);
    }
  }

  Shape cart;
  cart.kind = Shape::Kind::box;
  cart.box = {0.6, 0.4};
  for (int i = 0; i < k.carts; ++i) {
    const double y =
        snap(aisle_centre(k, d.draw_int(0, k.aisles - 1)) + d.draw(-(k.aisle_width / 2 - 0.3), k.aisle_width / 2 - 0.3));
    Pose p{0.0, y, d.coin() ? 0.0 : snap(kPi, 1e-4)};
    bool placed = false;
    for (int t = 0; t < 100 && !placed; ++t) {
      p.x = d.draw(x0 + 0.4, x1 - 0.4);
      placed = std::hypot(p.x - s.robot.start.x, p.y - s.robot.start.y) >= 1.2 &&
               (Vec2(p.x, p.y) - s.robot.goal).norm() >= 1.2 && d.fits(cart, p, 0.3);
    }
    if (!placed) {
      why = "no room for cart " + std::to_string(i + 1) + " of " + std::to_string(k.carts);
      return false;
    }
    ObstacleSpec& o = d.add("cart", cart, p);
    o.limits = mover_limits(s, k.speed);
    const double wait = d.draw(0.0, 4.0, 0.1);
    if (wait > 0.0) o.script.push_back(wait_step(wait));
    const Vec2 ahead(p.theta == 0.0 ? x1 - 0.4 : x0 + 0.4, y), back(p.theta == 0.0 ? x0 + 0.4 : x1 - 0.4, y);
    o.script.push_back(goto_step({ahead, back}, k.speed));
    o.repeat = true;
  }
  return true;
}

}  // namespace

Generated warehouse(std::uint64_t seed, const std::vector<std::string>& sets, const std::string& label) {
  return generate<WarehouseKnobs>("warehouse", seed, sets, label, draw);
}

const format::Block& warehouse_knobs() { return format::block<WarehouseKnobs>(); }

}  // namespace ramp::sim::gen
