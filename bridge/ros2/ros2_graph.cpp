#include "bridge/ros2/ros2_graph.hpp"

#include <cstdlib>
#include <stdexcept>

#include "bridge/graph_names.hpp"

namespace ramp::bridge::ros2 {

namespace {
std::string ros_namespace() {
  const char* ns = std::getenv("ROS_NAMESPACE");
  return ns ? ns : "";
}
}  // namespace

std::optional<int> domain_id(const char* env, std::string& why) {
  if (!env || !*env) return 0;
  const std::string s = env;
  bool digits = s.size() <= 3;
  for (char c : s) digits = digits && c >= '0' && c <= '9';
  const int d = digits ? std::atoi(s.c_str()) : -1;
  if (d < 0 || d > kMaxDomainId) {
    why = "ROS_DOMAIN_ID '" + s + "' is not a ROS 2 domain id (an integer 0 to " + std::to_string(kMaxDomainId) + ")";
    return std::nullopt;
  }
  return d;
}

int domain_id_from_env() {
  std::string why;
  const auto d = domain_id(std::getenv("ROS_DOMAIN_ID"), why);
  if (!d) throw std::runtime_error(why);
  return *d;
}

std::string dds_topic(const std::string& name, const std::string& node) {
  return "rt" + resolve_name(name, ros_namespace(), node);
}

std::vector<std::string> problems(const sim::Scenario& sc, const std::string& node) {
  std::vector<std::string> out;
  std::string why;
  if (!domain_id(std::getenv("ROS_DOMAIN_ID"), why)) out.push_back(why);
  const auto check = [&](const std::string& key, const std::string& topic) {
    const std::string resolved = resolve_name(topic, ros_namespace(), node);
    const std::string p = ros2_name_problem(resolved);
    if (!p.empty()) out.push_back(key + ": '" + topic + "' (" + resolved + ") is not a ROS 2 topic name: " + p);
  };
  check("bridge.cmd_vel", sc.bridge.cmd_vel);
  check("bridge.odom", sc.bridge.odom);
  for (std::size_t i = 0; i < sc.obstacles.size(); ++i)
    if (!sc.obstacles[i].is_static) check("bridge.obstacle_odom." + sc.obstacles[i].name, sc.bridge.obstacle_odom[i]);
  return out;
}

}  // namespace ramp::bridge::ros2
