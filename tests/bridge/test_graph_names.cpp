// ROS graph names the transports share: frame ids after topics, resolution in a namespace as
// ROS 1 does it, and the names ROS 2 refuses.

#include <catch2/catch.hpp>

#include "bridge/graph_names.hpp"

using namespace ramp::bridge;

TEST_CASE("graph names: frame ids named after odometry topics", "[bridge][names]") {
  CHECK(frame_of("odom") == "odom");
  CHECK(frame_of("/ob1/odom") == "ob1/odom");
  CHECK(child_frame_of("/odom") == "base_footprint");
  CHECK(child_frame_of("/robot1/odom") == "robot1/base_footprint");
  CHECK(child_frame_of("a/b/odom") == "a/b/base_footprint");
}

TEST_CASE("graph names: global, relative and private names resolved as ROS 1 resolves them", "[bridge][names]") {
  CHECK(resolve_name("/cmd_vel", "/robot1", "ramp") == "/cmd_vel");
  CHECK(resolve_name("cmd_vel", "", "ramp") == "/cmd_vel");
  CHECK(resolve_name("cmd_vel", "/", "ramp") == "/cmd_vel");
  CHECK(resolve_name("cmd_vel", "robot1", "ramp") == "/robot1/cmd_vel");
  CHECK(resolve_name("odom", "/robot1/", "ramp") == "/robot1/odom");
  CHECK(resolve_name("ob1/odom", "/lab/robot1", "ramp") == "/lab/robot1/ob1/odom");
  CHECK(resolve_name("~cmd", "/robot1", "ramp") == "/robot1/ramp/cmd");
  CHECK(resolve_name("~/cmd", "", "ramp") == "/ramp/cmd");
}

TEST_CASE("graph names: what ROS 2 refuses of the names ROS 1 takes", "[bridge][names]") {
  CHECK(ros2_name_problem("/cmd_vel") == "");
  CHECK(ros2_name_problem("/robot_1/odom") == "");
  CHECK(ros2_name_problem("/ob1/2nd/odom") == "token '2nd' starts with a digit");
  CHECK(ros2_name_problem("/7/odom") == "token '7' starts with a digit");
  CHECK(ros2_name_problem("/a//b") == "has an empty token ('//')");
  CHECK(ros2_name_problem("/a/") == "ends in '/'");
  CHECK(ros2_name_problem("/a-b") == "has the character '-' (letters, digits and '_' only)");
  CHECK(ros2_name_problem("odom") == "not a fully qualified name");
}
