#include "sim/scenario_loader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <type_traits>

#include "planner/registry.hpp"
#include "sim/footprint_geometry.hpp"
#include "sim/scenario_overrides.hpp"
#include "sim/scenario_schema.hpp"
#include "sim/yaml_tree.hpp"

namespace ramp::sim {

std::string LoadError::str() const {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

namespace {

using schema::Ctx;
using yaml::Mark;
using yaml::Node;

constexpr std::size_t kMaxErrors = 50;       // errors reported in one pass, the last one saying so
constexpr std::size_t kMaxObstacles = 1000;  // obstacles in one scenario
constexpr std::size_t kMaxNameLength = 64;   // scenario and obstacle names [characters]
constexpr double kMinSize = 0.01;            // smallest radius, box side or polygon edge [m]
constexpr double kTolerance = 1e-9;          // geometric tolerance of containment and overlap [m]
constexpr double kMinPhysicsHz = 1.0, kMaxPhysicsHz = 1e5;  // [1/s]
constexpr double kInf = std::numeric_limits<double>::infinity();

struct TooManyErrors {};

/// "%g" of a number, as messages and the documentation show it.
std::string num(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string dotted(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }
std::string dotted(const std::string& path, std::size_t i) { return dotted(path, std::to_string(i)); }

/// A scalar's text for a message: quoted, shortened.
std::string shown(const std::string& s) {
  std::string t = s.size() > 40 ? s.substr(0, 37) + "..." : s;
  for (auto& c : t)
    if (c == '\n' || c == '\r' || c == '\t') c = ' ';
  return "'" + t + "'";
}

std::string describe(const Node& n) {
  switch (n.kind) {
    case Node::Kind::null: return "an empty value";
    case Node::Kind::seq: return "a list";
    case Node::Kind::map: return "a map";
    case Node::Kind::scalar: return (n.quoted ? "the string " : "") + shown(n.value);
  }
  return "?";
}

// ---- scalars (YAML 1.2 core schema, strictly: a quoted scalar is never a number or a bool) ----

enum class Parsed { ok, not_number, non_finite, out_of_range };

bool digits(const std::string& s, std::size_t& i) {
  const std::size_t b = i;
  while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
  return i > b;
}

Parsed parse_double(const std::string& s, double& out) {
  std::size_t i = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  const std::string body = s.substr(i);
  if (body == ".inf" || body == ".Inf" || body == ".INF") return Parsed::non_finite;
  if (i == 0 && (s == ".nan" || s == ".NaN" || s == ".NAN")) return Parsed::non_finite;
  std::size_t k = i;
  const bool int_part = digits(s, k);
  bool frac_part = false;
  if (k < s.size() && s[k] == '.') {
    ++k;
    frac_part = digits(s, k);
  }
  if (!int_part && !frac_part) return Parsed::not_number;
  if (k < s.size() && (s[k] == 'e' || s[k] == 'E')) {
    ++k;
    if (k < s.size() && (s[k] == '-' || s[k] == '+')) ++k;
    if (!digits(s, k)) return Parsed::not_number;
  }
  if (k != s.size()) return Parsed::not_number;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  if (r.ec != std::errc() || r.ptr != s.data() + s.size()) return Parsed::not_number;
  return std::isfinite(out) ? Parsed::ok : Parsed::non_finite;
}

/// [-+]?[0-9]+ into a signed or unsigned 64-bit integer.
template <class Int>
Parsed parse_int(const std::string& s, Int& out) {
  std::size_t k = (!s.empty() && (s[0] == '-' || s[0] == '+')) ? 1 : 0;
  if (!digits(s, k) || k != s.size()) return Parsed::not_number;
  if (s[0] == '-' && std::is_unsigned_v<Int>) return Parsed::out_of_range;
  const char* first = s.data() + (s[0] == '+' ? 1 : 0);
  const auto r = std::from_chars(first, s.data() + s.size(), out);
  if (r.ec == std::errc::result_out_of_range) return Parsed::out_of_range;
  return r.ec == std::errc() ? Parsed::ok : Parsed::not_number;
}

bool parse_bool(const std::string& s, bool& out) {
  if (s == "true" || s == "True" || s == "TRUE") return out = true, true;
  if (s == "false" || s == "False" || s == "FALSE") return out = false, true;
  return false;
}

/// What a number must be.
enum class Sign { any, positive, non_negative };

/// A value in a map, with the position to report when it is absent or empty.
struct Field {
  const Node* node{nullptr};  ///< nullptr: absent
  Mark key_mark;              ///< the key, or the map when absent
  std::string path;           ///< dotted path, e.g. robot.limits.v
};

/// Collects LoadErrors and reads scenario values into structs, reporting what is wrong.
class Checker {
 public:
  Checker(std::string file, std::vector<std::string> overrides)
      : file_(std::move(file)), overrides_(std::move(overrides)) {}

  std::vector<LoadError> errors;

  void error(const Mark& m, const std::string& message) {
    if (errors.size() + 1 >= kMaxErrors) {
      errors.push_back(make(m, "too many errors; stopping after " + std::to_string(errors.size())));
      throw TooManyErrors{};
    }
    errors.push_back(make(m, message));
  }
  void problem(const yaml::Problem& p) { error(p.mark, p.message); }

  LoadError make(const Mark& m, std::string message) const {
    LoadError e;
    if (m.source > 0) {
      e.file = "--set";
      e.line = m.source;
      e.column = m.column + 1;
      if (message.find("'" + overrides_[static_cast<std::size_t>(m.source - 1)] + "'") == std::string::npos)
        message += " (in --set '" + overrides_[static_cast<std::size_t>(m.source - 1)] + "')";
    } else {
      e.file = file_;
      e.line = m.line + 1;
      e.column = m.column + 1;
    }
    e.message = std::move(message);
    return e;
  }

  /// Where to report a problem with a field's value.
  static Mark at(const Field& f) {
    if (!f.node) return f.key_mark;
    if (f.node->kind == Node::Kind::null && f.node->mark.source == 0) return f.key_mark;  // `key:` with nothing
    return f.node->mark;
  }

  // ---- maps ----

  static Field get(const Field& map, const std::string& key) {
    Field f;
    f.path = dotted(map.path, key);
    f.key_mark = map.node ? map.node->mark : Mark{};
    if (map.node && map.node->kind == Node::Kind::map) {
      const int i = map.node->index_of(key);
      if (i >= 0) {
        f.node = &map.node->items[static_cast<std::size_t>(i)];
        f.key_mark = map.node->key_marks[static_cast<std::size_t>(i)];
      }
    }
    return f;
  }

  static Field item(const Field& list, std::size_t i) {
    return Field{&list.node->items[i], list.node->items[i].mark, dotted(list.path, i)};
  }

  /// A map whose keys are all allowed in `ctx`; false (after an error) if it is not a map.
  /// With `empty_ok`, an empty value (`planner:` with nothing) is taken as absent.
  bool map(const Field& f, Ctx ctx, const std::string& what, bool empty_ok = false) {
    if (!f.node || (empty_ok && f.node->kind == Node::Kind::null)) return false;
    if (f.node->kind != Node::Kind::map) {
      error(at(f), name(f) + "expected " + what + ", got " + describe(*f.node));
      return false;
    }
    const auto& allowed = schema::keys(ctx);
    for (std::size_t i = 0; i < f.node->keys.size(); ++i)
      if (std::find(allowed.begin(), allowed.end(), f.node->keys[i]) == allowed.end())
        error(f.node->key_marks[i],
              schema::unknown_key(f.node->keys[i], f.path.empty() ? "the top level" : f.path, allowed));
    return true;
  }

  bool required(const Field& f, const std::string& in) {
    if (f.node) return true;
    const std::size_t dot = f.path.rfind('.');
    const std::string key = dot == std::string::npos ? f.path : f.path.substr(dot + 1);
    error(f.key_mark, "missing required key '" + key + "' in " + in);
    return false;
  }

  // ---- scalars ----

  /// A number (absent: false, no error).
  bool number(const Field& f, double& out, Sign sign = Sign::any) {
    if (!f.node) return false;
    const Node& n = *f.node;
    if (n.kind != Node::Kind::scalar || n.quoted) {
      error(at(f), name(f) + "expected a number, got " + describe(n));
      return false;
    }
    double v = 0.0;
    switch (parse_double(n.value, v)) {
      case Parsed::ok: break;
      case Parsed::not_number: error(at(f), name(f) + "expected a number, got " + describe(n)); return false;
      case Parsed::non_finite: error(at(f), name(f) + "must be a finite number, got " + describe(n)); return false;
      case Parsed::out_of_range: error(at(f), name(f) + "number out of range: " + describe(n)); return false;
    }
    if (sign == Sign::positive && !(v > 0.0)) {
      error(at(f), name(f) + "must be > 0, got " + num(v));
      return false;
    }
    if (sign == Sign::non_negative && v < 0.0) {
      error(at(f), name(f) + "must be >= 0, got " + num(v));
      return false;
    }
    out = v;
    return true;
  }

  /// A number in [lo, hi].
  bool number_in(const Field& f, double& out, double lo, double hi) {
    double v = 0.0;
    if (!number(f, v)) return false;
    if (v < lo || v > hi) {
      error(at(f), name(f) + "must be between " + num(lo) + " and " + num(hi) + ", got " + num(v));
      return false;
    }
    out = v;
    return true;
  }

  /// An integer in [lo, hi].
  bool integer_in(const Field& f, int& out, double lo, double hi) {
    if (!f.node) return false;
    const Node& n = *f.node;
    std::int64_t v = 0;
    if (n.kind != Node::Kind::scalar || n.quoted || parse_int(n.value, v) == Parsed::not_number) {
      error(at(f), name(f) + "expected an integer, got " + describe(n));
      return false;
    }
    if (parse_int(n.value, v) != Parsed::ok || static_cast<double>(v) < lo || static_cast<double>(v) > hi) {
      error(at(f), name(f) + "must be an integer between " + num(lo) + " and " + num(hi) + ", got " + describe(n));
      return false;
    }
    out = static_cast<int>(v);
    return true;
  }

  bool boolean(const Field& f, bool& out) {
    if (!f.node) return false;
    const Node& n = *f.node;
    if (n.kind != Node::Kind::scalar || n.quoted || !parse_bool(n.value, out)) {
      error(at(f), name(f) + "expected true or false, got " + describe(n));
      return false;
    }
    return true;
  }

  bool text(const Field& f, std::string& out) {
    if (!f.node) return false;
    if (f.node->kind != Node::Kind::scalar) {
      error(at(f), name(f) + "expected text, got " + describe(*f.node));
      return false;
    }
    out = f.node->value;
    return true;
  }

  /// A list of `min_n` to `max_n` numbers.
  bool numbers(const Field& f, std::vector<double>& out, std::size_t min_n, std::size_t max_n, Sign sign,
               const std::string& what) {
    if (!f.node) return false;
    if (f.node->kind != Node::Kind::seq || f.node->items.size() < min_n || f.node->items.size() > max_n) {
      const std::string got = f.node->kind == Node::Kind::seq ? std::to_string(f.node->items.size()) + " items"
                                                               : describe(*f.node);
      error(at(f), name(f) + "expected " + what + ", got " + got);
      return false;
    }
    out.assign(f.node->items.size(), 0.0);
    bool ok = true;
    for (std::size_t i = 0; i < out.size(); ++i) ok = number(item(f, i), out[i], sign) && ok;
    return ok;
  }

  bool pair(const Field& f, std::array<double, 2>& out, Sign sign, const std::string& what) {
    std::vector<double> v;
    if (!numbers(f, v, 2, 2, sign, what)) return false;
    out = {v[0], v[1]};
    return true;
  }

  bool pose(const Field& f, Pose& out) {
    std::vector<double> v;
    if (!numbers(f, v, 3, 3, Sign::any, "a pose [x, y, theta]")) return false;
    out = {v[0], v[1], v[2]};
    return true;
  }

  /// A range [min, max] with min <= max.
  bool range(const Field& f, std::array<double, 2>& out, Sign sign, const std::string& what) {
    std::array<double, 2> r{0, 0};
    if (!pair(f, r, sign, what)) return false;
    if (r[0] > r[1]) {
      error(at(f), name(f) + "min " + num(r[0]) + " is greater than max " + num(r[1]));
      return false;
    }
    out = r;
    return true;
  }

  static std::string name(const Field& f) { return f.path.empty() ? "" : f.path + ": "; }

  static SourceMark source_mark(const Mark& m) {
    if (m.source != 0) return {};
    return {m.line + 1, m.column + 1};
  }

 private:
  std::string file_;
  std::vector<std::string> overrides_;
};

// ---- the scenario ----

bool valid_name(const std::string& s, bool upper_ok) {
  if (s.empty() || s.size() > kMaxNameLength) return false;
  return std::all_of(s.begin(), s.end(), [&](char c) {
    return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || (upper_ok && c >= 'A' && c <= 'Z');
  });
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Where a body's footprint and centre must be.
struct Region {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const {
    return x >= x0 - kTolerance && x <= x1 + kTolerance && y >= y0 - kTolerance && y <= y1 + kTolerance;
  }
  bool contains(const Bounds& b) const { return contains(b.x0, b.y0) && contains(b.x1, b.y1); }
  std::string str() const { return "[" + num(x0) + ", " + num(x1) + "] x [" + num(y0) + ", " + num(y1) + "]"; }
};

std::string str(const Bounds& b) { return "[" + num(b.x0) + ", " + num(b.x1) + "] x [" + num(b.y0) + ", " + num(b.y1) + "]"; }

class ScenarioReader {
 public:
  explicit ScenarioReader(Checker& c) : c_(c) {}

  std::optional<Scenario> read(const Node& root) {
    Scenario s;
    const Field top{&root, root.mark, ""};
    if (root.kind != Node::Kind::map) {
      c_.error(root.mark, "the top level must be a map of scenario keys (" + schema::join(schema::keys(Ctx::root)) +
                              "), got " + describe(root));
      return std::nullopt;
    }
    c_.map(top, Ctx::root, "a map");

    const Field name = Checker::get(top, "name");
    if (c_.required(name, "the top level") && c_.text(name, s.name) && !valid_name(s.name, false))
      c_.error(Checker::at(name), "name: " + shown(s.name) + " must match [a-z0-9_-]+ (at most " +
                                      std::to_string(kMaxNameLength) + " characters): it names output folders");
    c_.text(Checker::get(top, "description"), s.description);
    read_seed(Checker::get(top, "seed"), s.seed);
    c_.number(Checker::get(top, "duration"), s.duration, Sign::positive);

    const Field world = Checker::get(top, "world");
    const bool world_ok = c_.required(world, "the top level") && read_world(world, s.world);
    if (world_ok) {
      const auto& w = s.world;
      region_ = {0.0, 0.0, w.size[0], w.size[1]};
      grown_ = {-w.margin, -w.margin, w.size[0] + w.margin, w.size[1] + w.margin};
      world_ = &s.world;
    }

    const Field robot = Checker::get(top, "robot");
    if (c_.required(robot, "the top level")) read_robot(robot, s.robot);

    const Field obstacles = Checker::get(top, "obstacles");
    if (obstacles.node) read_obstacles(obstacles, s);

    const Field planner = Checker::get(top, "planner");
    if (c_.map(planner, Ctx::planner, "a map of planner settings", true)) read_planner(planner, s.planner);

    const Field sim = Checker::get(top, "sim");
    if (c_.map(sim, Ctx::sim, "a map of simulator settings", true)) {
      c_.number_in(Checker::get(sim, "physics_hz"), s.sim.physics_hz, kMinPhysicsHz, kMaxPhysicsHz);
      c_.boolean(Checker::get(sim, "stop_on_collision"), s.sim.stop_on_collision);
    }

    read_bridge(top, s);

    if (world_ok) check_start_state();
    if (!c_.errors.empty()) return std::nullopt;
    return s;
  }

 private:
  /// What the reader knows about a body placed at the start, for the overlap checks.
  struct Placed {
    bool ok{false};
    PlacedFootprint footprint;
    Bounds box{0, 0, 0, 0};
    Mark mark;  ///< its start
    std::string what;
  };

  void read_seed(const Field& f, std::uint64_t& out) {
    if (!f.node) return;
    const Node& n = *f.node;
    std::uint64_t v = 0;
    const Parsed p = n.kind == Node::Kind::scalar && !n.quoted ? parse_int(n.value, v) : Parsed::not_number;
    if (p == Parsed::ok) out = v;
    else if (p == Parsed::out_of_range)
      c_.error(Checker::at(f), n.value.rfind("-", 0) == 0 ? "seed: must be a non-negative integer, got " + describe(n)
                                                          : "seed: must be at most 18446744073709551615, got " + describe(n));
    else c_.error(Checker::at(f), "seed: expected a non-negative integer, got " + describe(n));
  }

  bool read_world(const Field& f, WorldSpec& w) {
    if (!c_.map(f, Ctx::world, "a map with size, walls, margin")) return false;
    const Field size = Checker::get(f, "size");
    bool ok = c_.required(size, "world") && c_.pair(size, w.size, Sign::positive, "a size [w, h]");
    c_.boolean(Checker::get(f, "walls"), w.walls);
    const Field margin = Checker::get(f, "margin");
    if (margin.node) ok = c_.number(margin, w.margin, Sign::non_negative) && ok;
    return ok;
  }

  /// A shape; false (after errors) if it is not valid.
  bool read_shape(const Field& f, Shape& out) {
    if (!c_.map(f, Ctx::shape, "a shape: {octagon: R}, {circle: R}, {box: [w, h]} or {polygon: [[x, y], ...]}"))
      return false;
    const Node& n = *f.node;
    if (n.keys.size() != 1) {
      c_.error(n.mark, f.path + ": a shape has exactly one of octagon, circle, box, polygon" +
                           (n.keys.empty() ? std::string() : " (got " + schema::join(n.keys) + ")"));
      return false;
    }
    const std::string& kind = n.keys[0];
    const Field v = Checker::get(f, kind);
    Shape s;
    if (kind == "octagon" || kind == "circle") {
      s.kind = kind == "octagon" ? Shape::Kind::octagon : Shape::Kind::circle;
      if (!c_.number(v, s.radius, Sign::positive)) return false;
      if (s.radius < kMinSize) return small(v, s.radius);
    } else if (kind == "box") {
      s.kind = Shape::Kind::box;
      if (!c_.pair(v, s.box, Sign::positive, "a box size [w, h]")) return false;
      for (std::size_t i = 0; i < 2; ++i)
        if (s.box[i] < kMinSize) return small(Checker::item(v, i), s.box[i]);
    } else if (kind == "polygon") {
      s.kind = Shape::Kind::polygon;
      if (!read_polygon(v, s.polygon)) return false;
    } else {
      return false;  // an unknown key, reported by map()
    }
    out = s;
    return true;
  }

  bool small(const Field& f, double v) {
    c_.error(Checker::at(f), f.path + ": must be at least " + num(kMinSize) + " m, got " + num(v));
    return false;
  }

  bool read_polygon(const Field& f, std::vector<Vec2>& out) {
    if (!f.node) return false;
    const Node& n = *f.node;
    if (n.kind != Node::Kind::seq || n.items.size() < 3 || n.items.size() > 8) {
      const std::string got = n.kind == Node::Kind::seq ? std::to_string(n.items.size()) + " vertices" : describe(n);
      c_.error(Checker::at(f), f.path + ": expected 3 to 8 vertices [[x, y], ...], got " + got);
      return false;
    }
    std::vector<Vec2> p;
    bool ok = true;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      std::array<double, 2> v{0, 0};
      ok = c_.pair(Checker::item(f, i), v, Sign::any, "a vertex [x, y]") && ok;
      p.emplace_back(v[0], v[1]);
    }
    if (!ok) return false;
    const std::size_t m = p.size();
    for (std::size_t i = 0; i < m; ++i)
      if ((p[(i + 1) % m] - p[i]).norm() < kMinSize) {
        c_.error(Checker::item(f, (i + 1) % m).node->mark,
                 f.path + ": vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % m) +
                     " are closer than " + num(kMinSize) + " m");
        return false;
      }
    int left = 0, right = 0;
    double turning = 0.0;  // sum of exterior angles [rad]: 2 pi for a simple convex polygon
    std::size_t first_right = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Vec2 e0 = p[(i + 1) % m] - p[i], e1 = p[(i + 2) % m] - p[(i + 1) % m];
      const double c = cross(e0, e1);
      if (c > 0.0) ++left;
      else if (right++ == 0) first_right = (i + 1) % m;
      turning += std::atan2(c, e0.dot(e1));
    }
    if (right == static_cast<int>(m)) {
      c_.error(n.mark, f.path + ": vertices are clockwise; list them counter-clockwise");
      return false;
    }
    if (right > 0) {
      c_.error(Checker::item(f, first_right).node->mark,
               f.path + ": not convex (vertex " + std::to_string(first_right) + " does not turn left)");
      return false;
    }
    if (turning > 2.0 * kPi + 1e-6) {
      c_.error(n.mark, f.path + ": not convex (the outline crosses itself)");
      return false;
    }
    out = p;
    return true;
  }

  /// Limits given in a map override `inout` key by key.
  bool read_limits(const Field& f, Limits& inout) {
    if (!c_.map(f, Ctx::limits, "a map of limits (v, w, a, alpha, min_radius)", true))
      return !f.node || f.node->kind == Node::Kind::null;
    bool ok = true;
    const auto one = [&](const char* key, double& field) {
      const Field k = Checker::get(f, key);
      if (k.node) ok = c_.number(k, field, Sign::positive) && ok;
    };
    one("v", inout.v);
    one("w", inout.w);
    one("a", inout.a);
    one("alpha", inout.alpha);
    one("min_radius", inout.min_radius);
    return ok;
  }

  void read_robot(const Field& f, RobotSpec& r) {
    if (!c_.map(f, Ctx::robot, "a map of robot settings")) return;
    robot_.what = "the robot";
    const Field shape = Checker::get(f, "shape");
    robot_shape_ok_ = !shape.node || read_shape(shape, r.shape);
    robot_shape_ = r.shape;
    bool ok = robot_shape_ok_;

    const Field start = Checker::get(f, "start");
    ok = c_.required(start, "robot") && c_.pose(start, r.start) && ok;
    robot_.mark = Checker::at(start);
    if (start.node && world_ && ok) ok = centre_inside(start, r.start, region_, "the world");

    const Field goal = Checker::get(f, "goal");
    std::vector<double> g;
    if (c_.required(goal, "robot") && c_.numbers(goal, g, 2, 3, Sign::any, "a position [x, y] or a pose [x, y, theta]")) {
      r.goal = Vec2(g[0], g[1]);
      r.has_goal_theta = g.size() == 3;
      if (r.has_goal_theta) r.goal_theta = g[2];
      if (world_) centre_inside(goal, Pose{g[0], g[1], 0.0}, region_, "the world");
    }
    c_.number(Checker::get(f, "goal_tolerance"), r.goal_tolerance, Sign::positive);
    read_limits(Checker::get(f, "limits"), r.limits);
    robot_limits_ = r.limits;
    c_.number(Checker::get(f, "wheel_base"), r.wheel_base, Sign::positive);

    const Field me = Checker::get(f, "motion_error");
    if (c_.map(me, Ctx::motion_error, "a map of motion errors", true)) {
      c_.pair(Checker::get(me, "wheel_bias"), r.motion_error.wheel_bias, Sign::positive, "two wheel gains [left, right]");
      c_.number(Checker::get(me, "wheel_noise"), r.motion_error.wheel_noise, Sign::non_negative);
      c_.number(Checker::get(me, "period"), r.motion_error.period, Sign::positive);
      c_.pair(Checker::get(me, "odometry"), r.motion_error.odometry, Sign::non_negative,
              "two error rates [position per metre, heading per radian]");
    }
    if (ok) place_body(robot_, start, r.shape, r.start);
  }

  bool centre_inside(const Field& f, const Pose& p, const Region& region, const std::string& what) {
    if (region.contains(p.x, p.y)) return true;
    c_.error(Checker::at(f), f.path + ": (" + num(p.x) + ", " + num(p.y) + ") is outside " + what + " " + region.str());
    return false;
  }

  /// Keeps the footprint for the overlap checks after checking it lies where it must.
  void place_body(Placed& b, const Field& start, const Shape& shape, const Pose& pose) {
    b.footprint = place(shape, pose);
    b.box = bounds(b.footprint);
    b.mark = Checker::at(start);
    b.ok = true;
    if (!world_) return;
    if (world_->walls && !region_.contains(b.box)) {
      c_.error(b.mark, start.path + ": " + b.what + " overlaps the walls at the start: its footprint " + str(b.box) +
                           " must lie inside the world " + region_.str() + " when walls: true");
      b.ok = false;
    } else if (!grown_.contains(b.box)) {
      c_.error(b.mark, start.path + ": " + b.what + "'s footprint " + str(b.box) +
                           " reaches outside the world grown by its margin " + grown_.str());
      b.ok = false;
    }
  }

  void read_obstacles(const Field& f, Scenario& s) {
    const Node& n = *f.node;
    if (n.kind == Node::Kind::null) return;  // `obstacles:` with nothing: none
    if (n.kind != Node::Kind::seq) {
      c_.error(Checker::at(f), "obstacles: expected a list of obstacles, got " + describe(n));
      return;
    }
    if (n.items.size() > kMaxObstacles) {
      c_.error(n.mark, "obstacles: " + std::to_string(n.items.size()) + " obstacles, at most " +
                           std::to_string(kMaxObstacles));
      return;
    }
    std::set<std::string> names;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      const Field o = Checker::item(f, i);
      ObstacleSpec spec;
      spec.shape = robot_shape_;
      spec.limits = robot_limits_;
      spec.mark = Checker::source_mark(o.node->mark);
      Placed placed;
      read_obstacle(o, spec, names, placed);
      s.obstacles.push_back(std::move(spec));
      obstacles_.push_back(std::move(placed));
    }
  }

  void read_obstacle(const Field& f, ObstacleSpec& o, std::set<std::string>& names, Placed& placed) {
    if (!c_.map(f, Ctx::obstacle, "an obstacle (a map with name, start, ...)")) return;
    const Field name = Checker::get(f, "name");
    if (c_.required(name, f.path) && c_.text(name, o.name)) {
      if (!valid_name(o.name, true) || o.name == "robot")
        c_.error(Checker::at(name), name.path + ": " + shown(o.name) + " must match [A-Za-z0-9_-]+ (at most " +
                                        std::to_string(kMaxNameLength) + " characters) and not be 'robot'");
      else if (!names.insert(o.name).second)
        c_.error(Checker::at(name), name.path + ": duplicate obstacle name " + shown(o.name));
    }
    placed.what = "obstacle " + shown(o.name);
    const Field shape = Checker::get(f, "shape");
    bool ok = !shape.node || read_shape(shape, o.shape);
    const Field start = Checker::get(f, "start");
    ok = c_.required(start, f.path) && c_.pose(start, o.start) && ok;
    if (start.node && world_ && ok) ok = centre_inside(start, o.start, grown_, "the world grown by its margin");
    c_.boolean(Checker::get(f, "static"), o.is_static);
    read_limits(Checker::get(f, "limits"), o.limits);
    const Field script = Checker::get(f, "script");
    if (script.node) read_script(script, o.script);
    if (o.is_static && script.node && !o.script.empty())
      c_.error(script.key_mark, script.path + ": a static obstacle has no script");
    c_.boolean(Checker::get(f, "repeat"), o.repeat);
    if (ok && (robot_shape_ok_ || shape.node)) place_body(placed, start, o.shape, o.start);
  }

  void read_script(const Field& f, std::vector<ScriptStep>& out) {
    const Node& n = *f.node;
    if (n.kind == Node::Kind::null) return;  // `script:` with nothing: no steps
    if (n.kind != Node::Kind::seq) {
      c_.error(Checker::at(f), f.path + ": expected a list of steps, got " + describe(n));
      return;
    }
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      ScriptStep step;
      if (read_step(Checker::item(f, i), step)) out.push_back(step);
    }
  }

  bool read_step(const Field& f, ScriptStep& st) {
    const auto& steps = schema::keys(Ctx::step);
    const Node& n = *f.node;
    st.mark = Checker::source_mark(n.mark);
    if (n.kind != Node::Kind::map || n.keys.size() != 1) {
      const std::string got = n.kind == Node::Kind::map ? (n.keys.empty() ? std::string("an empty map") : schema::join(n.keys))
                                                         : describe(n);
      c_.error(n.mark, f.path + ": a step is a map with one key, one of " + schema::join(steps) + "; got " + got);
      return false;
    }
    if (!c_.map(f, Ctx::step, "a step")) return false;
    const std::string& kind = n.keys[0];
    const Field v = Checker::get(f, kind);
    // Reads the keys of a step's map, all required.
    const auto body = [&](Ctx ctx) {
      if (!c_.map(v, ctx, "a map of " + schema::join(schema::keys(ctx)))) return false;
      bool ok = true;
      for (const auto& k : schema::keys(ctx)) ok = c_.required(Checker::get(v, k), v.path) && ok;
      return ok;
    };
    const auto time = [&]() { return c_.number(Checker::get(v, "time"), st.time, Sign::positive); };
    if (kind == "wait") {
      st.kind = ScriptStep::Kind::wait;
      return c_.number(v, st.time, Sign::positive);
    }
    if (kind == "stop") {
      st.kind = ScriptStep::Kind::stop;
      if (v.node->kind == Node::Kind::scalar && !v.node->quoted && v.node->value == "forever") {
        st.time = kInf;
        return true;
      }
      if (v.node->kind == Node::Kind::scalar && !v.node->quoted) {
        double t = 0.0;
        if (parse_double(v.node->value, t) == Parsed::not_number) {
          c_.error(Checker::at(v), v.path + ": expected a time in seconds or 'forever', got " + describe(*v.node));
          return false;
        }
      }
      return c_.number(v, st.time, Sign::positive);
    }
    if (kind == "straight") {
      st.kind = ScriptStep::Kind::straight;
      bool ok = body(Ctx::straight);
      ok = c_.number(Checker::get(v, "speed"), st.speed) && ok;
      return time() && ok;
    }
    if (kind == "turn") {
      st.kind = ScriptStep::Kind::turn;
      bool ok = body(Ctx::turn);
      ok = c_.number(Checker::get(v, "rate"), st.rate) && ok;
      return time() && ok;
    }
    if (kind == "arc") {
      st.kind = ScriptStep::Kind::arc;
      bool ok = body(Ctx::arc);
      ok = c_.number(Checker::get(v, "speed"), st.speed) && ok;
      ok = c_.number(Checker::get(v, "rate"), st.rate) && ok;
      return time() && ok;
    }
    if (kind == "s_motion") {
      st.kind = ScriptStep::Kind::s_motion;
      bool ok = body(Ctx::s_motion);
      ok = c_.range(Checker::get(v, "speed"), st.speed_range, Sign::any, "a speed range [V1, V2]") && ok;
      ok = c_.range(Checker::get(v, "rate"), st.rate_range, Sign::non_negative, "a turn-rate range [W1, W2]") && ok;
      ok = c_.range(Checker::get(v, "switch"), st.switch_range, Sign::positive, "a leg-length range [T1, T2]") && ok;
      return time() && ok;
    }
    if (kind == "goto") {
      st.kind = ScriptStep::Kind::go_to;
      bool ok = body(Ctx::go_to);
      ok = c_.number(Checker::get(v, "speed"), st.speed, Sign::positive) && ok;
      return read_points(Checker::get(v, "points"), st.points) && ok;
    }
    return false;  // an unknown step, reported by map()
  }

  bool read_points(const Field& f, std::vector<Vec2>& out) {
    if (!f.node) return false;
    const Node& n = *f.node;
    if (n.kind != Node::Kind::seq || n.items.empty()) {
      c_.error(Checker::at(f), f.path + ": expected at least one point [[x, y], ...], got " +
                                   (n.kind == Node::Kind::seq ? std::string("no points") : describe(n)));
      return false;
    }
    bool ok = true;
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      const Field p = Checker::item(f, i);
      std::array<double, 2> v{0, 0};
      if (!c_.pair(p, v, Sign::any, "a point [x, y]")) {
        ok = false;
        continue;
      }
      out.emplace_back(v[0], v[1]);
      if (!world_) continue;
      // Behind a wall a point cannot be reached: with walls it must lie in the world itself.
      if (world_->walls) ok = centre_inside(p, Pose{v[0], v[1], 0.0}, region_, "the walled world") && ok;
      else ok = centre_inside(p, Pose{v[0], v[1], 0.0}, grown_, "the world grown by its margin") && ok;
    }
    return ok;
  }

  void read_planner(const Field& f, planner::PlannerParams& p) {
    const Field mode = Checker::get(f, "mode");
    std::string m;
    if (c_.text(mode, m)) {
      const planner::PlannerEntry* e = planner::find_planner(m);
      if (!e) c_.error(Checker::at(mode), "planner.mode: unknown mode " + shown(m) + " (one of " + planner::planner_names() + ")");
      else if (!e->make) c_.error(Checker::at(mode), "planner.mode: " + shown(m) + " is not in this build: " + e->unavailable);
      else p.mode = m;
    }
    planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
      using T = std::decay_t<decltype(field)>;
      const Field k = Checker::get(f, info.key);
      if constexpr (std::is_same_v<T, bool>) c_.boolean(k, field);
      else if constexpr (std::is_same_v<T, int>) c_.integer_in(k, field, info.min, info.max);
      else c_.number_in(k, field, info.min, info.max);
    });
  }

  // ---- the bridge block ----

  /// A ROS graph name (rosgraph's is_legal_name, and no empty segment): a letter, '/' or '~'
  /// first, then letters, digits, '_' and single '/'; not ending in '/' (so "/" alone is refused, as "~").
  static bool ros_name(const std::string& s) {
    if (s.empty() || s.size() > 256) return false;
    const auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
    const auto word = [&](char c) { return alpha(c) || (c >= '0' && c <= '9') || c == '_'; };
    if (!alpha(s[0]) && s[0] != '/' && s[0] != '~') return false;
    for (std::size_t i = 1; i < s.size(); ++i)
      if (!(word(s[i]) || (s[i] == '/' && s[i - 1] != '/'))) return false;
    return s.back() != '/' && s != "~";
  }

  /// The default odometry topic of an obstacle: "<name>/odom", with characters that ROS names
  /// do not allow replaced by '_' and "obstacle_" in front of a name that starts with no letter.
  static std::string default_obstacle_topic(const std::string& name) {
    std::string n = name;
    for (char& c : n)
      if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
    if (n.empty() || !((n[0] >= 'a' && n[0] <= 'z') || (n[0] >= 'A' && n[0] <= 'Z'))) n = "obstacle_" + n;
    return n + "/odom";
  }

  bool topic(const Field& f, std::string& out) {
    std::string v;
    if (!c_.text(f, v)) return false;
    if (!ros_name(v)) {
      c_.error(Checker::at(f), f.path + ": " + shown(v) +
                                   " is not a ROS topic name (a letter, '/' or '~' first, then letters, digits, '_' "
                                   "and single '/', not ending in '/')");
      return false;
    }
    out = v;
    return true;
  }

  /// The bridge block; without one, the defaults. Topics are checked to be distinct either way,
  /// defaults included (each obstacle's default is reported at its name).
  void read_bridge(const Field& top, Scenario& s) {
    const Field f = Checker::get(top, "bridge");
    const Field obstacles = Checker::get(top, "obstacles");
    BridgeSpec& b = s.bridge;
    // Every topic with where to report it.
    std::vector<std::pair<std::string, Mark>> topics;
    b.obstacle_odom.clear();
    for (const ObstacleSpec& o : s.obstacles)
      b.obstacle_odom.push_back(o.is_static ? "" : default_obstacle_topic(o.name));
    std::vector<Mark> obstacle_marks(s.obstacles.size(), f.key_mark);
    for (std::size_t k = 0; k < s.obstacles.size() && obstacles.node; ++k)
      obstacle_marks[k] = Checker::at(Checker::get(Checker::item(obstacles, k), "name"));
    Mark cmd_mark = f.key_mark, odom_mark = f.key_mark;

    if (c_.map(f, Ctx::bridge, "a map of bridge settings", true)) {
      const Field node = Checker::get(f, "node");
      std::string name;
      if (c_.text(node, name)) {
        if (!ros_name(name) || name.find('/') != std::string::npos || name[0] == '~')
          c_.error(Checker::at(node), "bridge.node: " + shown(name) +
                                          " is not a ROS node name (a letter first, then letters, digits and '_')");
        else b.node = name;
      }
      const Field cmd = Checker::get(f, "cmd_vel"), odom = Checker::get(f, "odom");
      if (topic(cmd, b.cmd_vel)) cmd_mark = Checker::at(cmd);
      if (topic(odom, b.odom)) odom_mark = Checker::at(odom);
      read_obstacle_topics(Checker::get(f, "obstacle_odom"), s, obstacle_marks);

      c_.number_in(Checker::get(f, "command_hz"), b.command_hz, 1.0, 1000.0);
      c_.number_in(Checker::get(f, "stale_timeout"), b.stale_timeout, 0.01, 60.0);
      c_.number_in(Checker::get(f, "startup_timeout"), b.startup_timeout, 0.1, 3600.0);
      const Field origin = Checker::get(f, "odom_origin");
      std::string o;
      if (c_.text(origin, o)) {
        if (o == "start") b.odom_origin = BridgeSpec::OdomOrigin::start;
        else if (o == "first") b.odom_origin = BridgeSpec::OdomOrigin::first;
        else c_.error(Checker::at(origin), "bridge.odom_origin: unknown origin " + shown(o) + " (one of start, first)");
      }
      c_.boolean(Checker::get(f, "use_stamps"), b.use_stamps);
      const Field odom_hz = Checker::get(f, "sim_odom_hz");
      if (c_.number_in(odom_hz, b.sim_odom_hz, 1.0, 1000.0)) {
        if (b.sim_odom_hz > s.sim.physics_hz + 1e-9)
          c_.error(Checker::at(odom_hz), "bridge.sim_odom_hz: " + num(b.sim_odom_hz) +
                                             " Hz is faster than the physics step rate sim.physics_hz " +
                                             num(s.sim.physics_hz) + " Hz");
        else if (2.0 / b.sim_odom_hz > b.stale_timeout + 1e-12)
          c_.error(Checker::at(odom_hz), "bridge.sim_odom_hz: " + num(b.sim_odom_hz) +
                                             " Hz gives fewer than two messages per bridge.stale_timeout " +
                                             num(b.stale_timeout) + " s: sim-ros would trip the stale-odometry stop");
      }
      c_.number_in(Checker::get(f, "sim_command_timeout"), b.sim_command_timeout, 0.0, 60.0);
      const Field cmd_type = Checker::get(f, "cmd_type");
      std::string ct;
      if (c_.text(cmd_type, ct)) {
        if (ct == "twist") b.cmd_type = BridgeSpec::CmdType::twist;
        else if (ct == "twist_stamped") b.cmd_type = BridgeSpec::CmdType::twist_stamped;
        else c_.error(Checker::at(cmd_type),
                      "bridge.cmd_type: unknown type " + shown(ct) + " (one of twist, twist_stamped)");
      }
      const Field odom_qos = Checker::get(f, "odom_qos");
      std::string oq;
      if (c_.text(odom_qos, oq)) {
        if (oq == "reliable") b.odom_qos = BridgeSpec::OdomQos::reliable;
        else if (oq == "sensor_data") b.odom_qos = BridgeSpec::OdomQos::sensor_data;
        else c_.error(Checker::at(odom_qos),
                      "bridge.odom_qos: unknown QoS " + shown(oq) + " (one of reliable, sensor_data)");
      }
    }

    topics.emplace_back(b.cmd_vel, cmd_mark);
    topics.emplace_back(b.odom, odom_mark);
    std::set<std::string> seen;  // a duplicate obstacle name is its own error
    for (std::size_t k = 0; k < s.obstacles.size(); ++k)
      if (seen.insert(s.obstacles[k].name).second && !b.obstacle_odom[k].empty())
        topics.emplace_back(b.obstacle_odom[k], obstacle_marks[k]);
    // "odom" and "/odom" are the same topic in the global namespace.
    const auto strip = [](const std::string& x) { return x[0] == '/' ? x.substr(1) : x; };
    for (std::size_t i = 0; i < topics.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (strip(topics[i].first) == strip(topics[j].first)) {
          c_.error(topics[i].second, "bridge: topic " + shown(topics[i].first) +
                                         " is used twice: robot commands, robot odometry and each moving obstacle's "
                                         "odometry need topics of their own (set them in bridge:)");
          break;
        }
  }

  /// bridge.obstacle_odom: obstacle name -> topic; each mark moves to where its topic is given.
  void read_obstacle_topics(const Field& f, Scenario& s, std::vector<Mark>& marks) {
    if (!f.node || f.node->kind == Node::Kind::null) return;  // `obstacle_odom:` with nothing: the defaults
    if (f.node->kind != Node::Kind::map) {
      c_.error(Checker::at(f), "bridge.obstacle_odom: expected a map of obstacle name to topic, got " +
                                   describe(*f.node));
      return;
    }
    std::vector<std::string> names;
    for (const ObstacleSpec& o : s.obstacles) names.push_back(o.name);
    for (std::size_t i = 0; i < f.node->keys.size(); ++i) {
      const std::string& key = f.node->keys[i];
      const auto it = std::find(names.begin(), names.end(), key);
      if (it == names.end()) {
        // schema's "unknown key 'x' in ... (did you mean ...)", said of an obstacle name
        const std::string unknown = schema::unknown_key(key, "bridge.obstacle_odom", names);
        c_.error(f.node->key_marks[i],
                 names.empty() ? "unknown obstacle '" + key + "' in bridge.obstacle_odom: the scenario has none"
                               : "unknown obstacle" + unknown.substr(std::string("unknown key").size()));
        continue;
      }
      const std::size_t k = static_cast<std::size_t>(it - names.begin());
      const Field t = Checker::get(f, key);
      if (s.obstacles[k].is_static) {
        c_.error(Checker::at(t), t.path + ": obstacle " + shown(key) +
                                     " is static: the bridge takes it from the scenario, it has no odometry topic");
        continue;
      }
      if (topic(t, s.bridge.obstacle_odom[k])) marks[k] = Checker::at(t);
    }
  }

  /// Bodies must not overlap at the start.
  void check_start_state() {
    const auto clash = [&](const Placed& a, const Placed& b) {
      return a.ok && b.ok && a.box.x0 < b.box.x1 && b.box.x0 < a.box.x1 && a.box.y0 < b.box.y1 &&
             b.box.y0 < a.box.y1 && overlaps(a.footprint, b.footprint, kTolerance);
    };
    for (std::size_t i = 0; i < obstacles_.size(); ++i) {
      const Placed& o = obstacles_[i];
      if (clash(o, robot_))
        c_.error(o.mark, dotted(dotted("obstacles", i), "start") + ": " + o.what + " overlaps the robot at the start");
      for (std::size_t j = 0; j < i; ++j)
        if (clash(o, obstacles_[j]))
          c_.error(o.mark, dotted(dotted("obstacles", i), "start") + ": " + o.what + " overlaps " + obstacles_[j].what +
                               " at the start");
    }
  }

  Checker& c_;
  const WorldSpec* world_{nullptr};  ///< set when the world is valid
  Region region_{0, 0, 0, 0}, grown_{0, 0, 0, 0};
  Shape robot_shape_;
  bool robot_shape_ok_{true};
  Limits robot_limits_;
  Placed robot_;
  std::vector<Placed> obstacles_;
};

/// Read at most max_bytes + 1 bytes of a file.
bool read_file(const std::string& path, std::size_t max_bytes, std::string& out, std::string& why) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec) {
    why = "cannot open: " + ec.message();
    return false;
  }
  if (!fs::exists(st)) {
    why = "cannot open: no such file";
    return false;
  }
  if (fs::is_directory(st)) {
    why = "is a directory, not a scenario file";
    return false;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "cannot open (permission denied?)";
    return false;
  }
  out.clear();
  char buf[65536];
  while (out.size() <= max_bytes) {  // one byte more than allowed is enough to refuse it
    in.read(buf, sizeof buf);
    if (in.gcount() <= 0) break;
    out.append(buf, static_cast<std::size_t>(in.gcount()));
  }
  if (in.bad()) {
    why = "cannot read";
    return false;
  }
  return true;
}

}  // namespace

LoadResult load_scenario_text(const std::string& text, const std::string& file, const std::vector<std::string>& overrides) {
  LoadResult result;
  Checker c(file, overrides);
  try {
    yaml::ParseResult parsed = yaml::parse(text);
    for (const auto& p : parsed.problems) c.problem(p);
    if (!parsed.root && parsed.problems.empty())
      c.error({}, "empty file: a scenario is a map with at least name, world and robot");

    std::vector<Override> parsed_overrides;
    std::vector<yaml::Problem> problems;
    for (std::size_t i = 0; i < overrides.size(); ++i)
      if (auto o = parse_override(overrides[i], static_cast<int>(i + 1), problems)) parsed_overrides.push_back(std::move(*o));
    if (parsed.root && parsed.root->kind == Node::Kind::map)
      for (const auto& o : parsed_overrides) apply_override(*parsed.root, o, problems);
    for (const auto& p : problems) c.problem(p);

    if (parsed.root) {
      ScenarioReader reader(c);
      result.scenario = reader.read(*parsed.root);
    }
  } catch (const TooManyErrors&) {
  } catch (const std::bad_alloc&) {
    c.errors.push_back(c.make({}, "out of memory while loading"));
  } catch (const std::exception& e) {
    c.errors.push_back(c.make({}, std::string("internal error while loading: ") + e.what()));
  }
  result.errors = std::move(c.errors);
  if (!result.errors.empty()) result.scenario.reset();
  if (result.scenario) result.scenario->source = file;
  return result;
}

LoadResult load_scenario_file(const std::string& path, const std::vector<std::string>& overrides) {
  const yaml::Limits limits;
  std::string text, why;
  if (!read_file(path, limits.max_bytes, text, why)) {
    LoadResult r;
    r.errors.push_back(LoadError{path, 1, 1, why});
    return r;
  }
  return load_scenario_text(text, path, overrides);
}

std::string planner_params_markdown() {
  std::ostringstream md;
  const auto row = [&](const std::string& key, const std::string& type, const std::string& unit, const std::string& value,
                       const std::string& allowed, const std::string& doc) {
    md << "| `" << key << "` | " << type << " | " << unit << " | `" << value << "` | " << allowed << " | " << doc << " |\n";
  };
  md << "| key | type | unit | default | allowed | meaning |\n|---|---|---|---|---|---|\n";
  row("mode", "text", "", "hybrid", "`hybrid`, `holonomic`, `direct`",
      "`hybrid`: RAMP-H (Bezier + straight-line hybrid trajectories); `holonomic`: straight segments with "
      "stop-and-rotate at knots (the paper's Table I baseline); `direct`: drive straight at the goal, no avoidance "
      "(a reference, not a planner)");
  planner::PlannerParams p;
  planner::for_each_param(p, [&](const planner::ParamInfo& info, auto& field) {
    using T = std::decay_t<decltype(field)>;
    if constexpr (std::is_same_v<T, bool>) {
      row(info.key, "bool", info.unit, field ? "true" : "false", "`true`, `false`", info.doc);
    } else {
      const std::string allowed = std::isinf(info.max) ? ">= " + num(info.min) : num(info.min) + " to " + num(info.max);
      row(info.key, std::is_same_v<T, int> ? "integer" : "number", info.unit, num(static_cast<double>(field)), allowed,
          info.doc);
    }
  });
  return md.str();
}

}  // namespace ramp::sim
