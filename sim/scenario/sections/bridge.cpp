// Reading bridge: its rates checked against each other and the physics rate, every topic
// distinct, obstacle topics addressed by obstacle name.

#include <algorithm>
#include <set>

#include "sim/scenario/block_reader.hpp"
#include "sim/scenario/sections/bridge.hpp"

namespace ramp::sim::format {
namespace {

using yaml::Mark;
using yaml::Node;

/// bridge.obstacle_odom: obstacle name -> topic; each mark moves to where its topic is given.
void read_obstacle_topics(Checker& c, const Key& k, const Field& f, Scenario& s, std::vector<Mark>& marks) {
  if (!f.node || f.node->kind == Node::Kind::null) return;  // `obstacle_odom:` with nothing: the defaults
  if (f.node->kind != Node::Kind::map) {
    c.error(Checker::at(f), "bridge.obstacle_odom: expected a map of obstacle name to topic, got " + describe(*f.node));
    return;
  }
  std::vector<std::string> names;
  for (const ObstacleSpec& o : s.obstacles) names.push_back(o.name);
  for (std::size_t i = 0; i < f.node->keys.size(); ++i) {
    const std::string& key = f.node->keys[i];
    const auto it = std::find(names.begin(), names.end(), key);
    if (it == names.end()) {
      // "unknown key 'x' in ... (did you mean ...)", said of an obstacle name
      const std::string unknown = unknown_key(key, "bridge.obstacle_odom", names);
      c.error(f.node->key_marks[i], names.empty()
                                        ? "unknown obstacle '" + key + "' in bridge.obstacle_odom: the scenario has none"
                                        : "unknown obstacle" + unknown.substr(std::string("unknown key").size()));
      continue;
    }
    const std::size_t n = static_cast<std::size_t>(it - names.begin());
    const Field t = Checker::get(f, key);
    if (s.obstacles[n].is_static) {
      c.error(Checker::at(t), t.path + ": obstacle " + shown(key) +
                                  " is static: the bridge takes it from the scenario, it has no odometry topic");
      continue;
    }
    if (read_value(c, k, t, s.bridge.obstacle_odom[n])) marks[n] = Checker::at(t);
  }
}

}  // namespace

std::string default_obstacle_topic(const std::string& name) {
  std::string n = name;
  for (char& c : n)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
  if (n.empty() || !((n[0] >= 'a' && n[0] <= 'z') || (n[0] >= 'A' && n[0] <= 'Z'))) n = "obstacle_" + n;
  return n + "/odom";
}

void read_bridge(Checker& c, const Field& top, Scenario& s) {
  const Field f = Checker::get(top, "bridge");
  const Field obstacles = Checker::get(top, "obstacles");
  BridgeSpec& b = s.bridge;
  b.obstacle_odom.clear();
  for (const ObstacleSpec& o : s.obstacles) b.obstacle_odom.push_back(o.is_static ? "" : default_obstacle_topic(o.name));
  // Where to report each topic: at its key when given, else at the bridge key or the obstacle's name.
  std::vector<Mark> obstacle_marks(s.obstacles.size(), f.key_mark);
  for (std::size_t k = 0; k < s.obstacles.size() && obstacles.node; ++k)
    obstacle_marks[k] = Checker::at(Checker::get(Checker::item(obstacles, k), "name"));
  Mark cmd_mark = f.key_mark, odom_mark = f.key_mark;

  const Block& block_ = block<BridgeSpec>();
  if (c.map(f, block_, block_.what, true)) {
    BlockReader r(c, f);
    r.after("cmd_vel", [&](const Field& v, bool ok) {
      if (ok) cmd_mark = Checker::at(v);
    });
    r.after("odom", [&](const Field& v, bool ok) {
      if (ok) odom_mark = Checker::at(v);
    });
    r.custom("obstacle_odom", [&](const Field& v) {
      read_obstacle_topics(c, block_.find("obstacle_odom")->key, v, s, obstacle_marks);
      return true;
    });
    r.after("sim_odom_hz", [&](const Field& v, bool ok) {
      if (!ok) return;
      if (b.sim_odom_hz > s.sim.physics_hz + 1e-9)
        c.error(Checker::at(v), "bridge.sim_odom_hz: " + num(b.sim_odom_hz) +
                                    " Hz is faster than the physics step rate sim.physics_hz " +
                                    num(s.sim.physics_hz) + " Hz");
      else if (2.0 / b.sim_odom_hz > b.stale_timeout + 1e-12)
        c.error(Checker::at(v), "bridge.sim_odom_hz: " + num(b.sim_odom_hz) +
                                    " Hz gives fewer than two messages per bridge.stale_timeout " +
                                    num(b.stale_timeout) + " s: sim-ros would trip the stale-odometry stop");
    });
    Table<BridgeSpec>::keys(b, r);
  }

  std::vector<std::pair<std::string, Mark>> topics{{b.cmd_vel, cmd_mark}, {b.odom, odom_mark}};
  std::set<std::string> seen;  // a duplicate obstacle name is its own error
  for (std::size_t k = 0; k < s.obstacles.size(); ++k)
    if (seen.insert(s.obstacles[k].name).second && !b.obstacle_odom[k].empty())
      topics.emplace_back(b.obstacle_odom[k], obstacle_marks[k]);
  // "odom" and "/odom" are the same topic in the global namespace.
  const auto strip = [](const std::string& x) { return !x.empty() && x[0] == '/' ? x.substr(1) : x; };
  for (std::size_t i = 0; i < topics.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (strip(topics[i].first) == strip(topics[j].first)) {
        c.error(topics[i].second, "bridge: topic " + shown(topics[i].first) +
                                      " is used twice: robot commands, robot odometry and each moving obstacle's "
                                      "odometry need topics of their own (set them in bridge:)");
        break;
      }
}

}  // namespace ramp::sim::format
