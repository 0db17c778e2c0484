#include "app/ros_transport.hpp"

#include <stdexcept>

#ifdef RAMP_HAVE_ROS
#include "bridge/ros_base.hpp"
#include "bridge/ros_sim.hpp"
#endif
#ifdef RAMP_HAVE_ROS2
#include "bridge/ros2/ros2_base.hpp"
#include "bridge/ros2/ros2_graph.hpp"
#include "bridge/ros2/ros2_sim.hpp"
#endif

namespace ramp::app {

namespace {
#ifdef RAMP_HAVE_ROS
constexpr bool kHaveRos1 = true;
#else
constexpr bool kHaveRos1 = false;
#endif
#ifdef RAMP_HAVE_ROS2
constexpr bool kHaveRos2 = true;
#else
constexpr bool kHaveRos2 = false;
#endif
}  // namespace

std::string ros_missing(int ros, const std::string& cmd) {
  if (ros == 1 && !kHaveRos1)
    return "ramp " + cmd + ": this ramp was built without ROS 1 (it needs roscpp, geometry_msgs and nav_msgs; "
                           "install them, e.g. with scripts/setup.sh, and configure with -DRAMP_WITH_ROS=ON)" +
           (kHaveRos2 ? std::string("; --ros 2 is built") : std::string());
  if (ros == 2 && !kHaveRos2)
    return "ramp " + cmd + ": this ramp was built without ROS 2 (it needs Cyclone DDS and its idlc: the Debian "
                           "packages cyclonedds-dev and cyclonedds-tools, e.g. with scripts/setup.sh; configure "
                           "with -DRAMP_WITH_ROS2=ON)";
  return "";
}

std::vector<std::string> ros_problems(const sim::Scenario& sc, int ros, const std::string& node) {
  std::vector<std::string> out;
  if (ros == 1 && sc.bridge.cmd_type == sim::BridgeSpec::CmdType::twist_stamped)
    out.push_back("bridge.cmd_type: twist_stamped needs --ros 2 (ROS 1 commands are geometry_msgs/Twist)");
#ifdef RAMP_HAVE_ROS2
  if (ros == 2) out = bridge::ros2::problems(sc, node);
#else
  (void)node;
#endif
  return out;
}

std::unique_ptr<bridge::Base> make_ros_base(const sim::Scenario& sc, int ros, bridge::StopFlag& stop) {
#ifdef RAMP_HAVE_ROS
  if (ros == 1) return std::make_unique<bridge::RosBase>(sc, stop);
#endif
#ifdef RAMP_HAVE_ROS2
  if (ros == 2) return std::make_unique<bridge::Ros2Base>(sc);
#endif
  (void)sc;
  (void)stop;
  throw std::runtime_error(ros_missing(ros, "bridge"));
}

sim::RunSummary run_ros_sim(const sim::Scenario& sc, int ros, bridge::StopFlag& stop, const bridge::Say& say) {
#ifdef RAMP_HAVE_ROS
  if (ros == 1) return bridge::run_sim_ros(sc, stop, say);
#endif
#ifdef RAMP_HAVE_ROS2
  if (ros == 2) return bridge::run_sim_ros2(sc, stop, say);
#endif
  (void)sc;
  (void)stop;
  (void)say;
  throw std::runtime_error(ros_missing(ros, "sim-ros"));
}

}  // namespace ramp::app
