#pragma once
// ROS 2's graph as DDS sees it, without a ROS 2 install: the domain (ROS_DOMAIN_ID), the
// namespace (ROS_NAMESPACE, as for ROS 1), and topic mangling: the ROS topic "/cmd_vel" is the
// DDS topic "rt/cmd_vel". What the scenario and the environment must be to run over ROS 2.

#include <optional>
#include <string>
#include <vector>

#include "sim/scenario/scenario.hpp"

namespace ramp::bridge::ros2 {

constexpr int kMaxDomainId = 232;  ///< ROS 2's highest domain id (DDS port mapping on UDP)

/// The DDS domain of a ROS_DOMAIN_ID value: 0 when unset (nullptr) or empty, as ROS 2;
/// nullopt, with `why`, when it is not an integer 0 to 232.
std::optional<int> domain_id(const char* env, std::string& why);
/// domain_id($ROS_DOMAIN_ID); throws std::runtime_error with `why` when it is bad.
int domain_id_from_env();

/// The DDS topic of a scenario topic for node `node`: "rt" and the fully qualified name,
/// relative names resolved in $ROS_NAMESPACE.
std::string dds_topic(const std::string& name, const std::string& node);

/// What keeps `sc` from running over ROS 2 as node `node`, a line each (empty: nothing):
/// ROS_DOMAIN_ID, and each topic as a ROS 2 name.
std::vector<std::string> problems(const sim::Scenario& sc, const std::string& node);

}  // namespace ramp::bridge::ros2
