#pragma once
// What every run of every planner must keep, whatever the scene and the hostile conditions:
// no planner fault (invalid_input), finite commands, odometry and ground truth, commands within
// the robot's speed limits, and accelerations within its limits away from contacts.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "planner/registry.hpp"
#include "sim/executive.hpp"

namespace ramp::sim::test {

/// The modes of this build (an unavailable one, e.g. ompl without OMPL, left out).
inline std::vector<std::string> available_modes() {
  std::vector<std::string> out;
  for (const auto& e : planner::planner_registry())
    if (e.make) out.push_back(e.name);
  return out;
}

inline bool finite(const BodyKinematics& k) {
  return std::isfinite(k.pose.x) && std::isfinite(k.pose.y) && std::isfinite(k.pose.theta) && std::isfinite(k.v) &&
         std::isfinite(k.w) && std::isfinite(k.lateral);
}
inline bool finite(const BodyState& s) {
  return std::isfinite(s.t) && std::isfinite(s.pose.x) && std::isfinite(s.pose.y) && std::isfinite(s.pose.theta) &&
         std::isfinite(s.v) && std::isfinite(s.w);
}

/// Counts of what a run broke; all zero for a good run.
struct RunFaults {
  int non_finite{0};      ///< frames with a non-finite command, odometry or body state
  int over_speed{0};      ///< commands beyond limits.v or limits.w
  int over_accel{0};      ///< robot steps away from contacts beyond limits.a or limits.alpha
  bool fault{false};      ///< the run ended as `fault` (a planner returned invalid_input)
  double worst_v{0.0}, worst_w{0.0};  ///< largest |command| [m/s, rad/s]
};

inline RunFaults faults_of(const Scenario& sc, const RunResult& r) {
  RunFaults f;
  const Limits& lim = sc.robot.limits;
  const auto& frames = r.recording.frames;
  constexpr double kSlack = 1e-6;  // relative
  const double dt = 1.0 / sc.sim.physics_hz;
  double contact_at = std::numeric_limits<double>::infinity();  // the robot's first contact
  for (const Event& e : r.recording.events)
    if (e.kind == Event::Kind::collision) contact_at = std::min(contact_at, e.t);
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const Frame& fr = frames[k];
    bool ok = std::isfinite(fr.command.v) && std::isfinite(fr.command.w) && finite(fr.odometry);
    for (const BodyKinematics& b : fr.bodies) ok = ok && finite(b);
    if (!ok) ++f.non_finite;
    f.worst_v = std::max(f.worst_v, std::abs(fr.command.v));
    f.worst_w = std::max(f.worst_w, std::abs(fr.command.w));
    if (std::abs(fr.command.v) > lim.v * (1 + kSlack) || std::abs(fr.command.w) > lim.w * (1 + kSlack)) ++f.over_speed;
    if (k == 0) continue;
    // Contacts push bodies: steps from the first contact on, or sliding sideways (touching), are
    // not the drive's alone.
    const BodyKinematics& a = frames[k - 1].bodies[0];
    const BodyKinematics& b = fr.bodies[0];
    if (fr.t >= contact_at - 1e-9 || std::abs(b.lateral) > 1e-6 || std::abs(a.lateral) > 1e-6) continue;
    if (std::abs(b.v - a.v) / dt > lim.a * (1 + 1e-3) || std::abs(b.w - a.w) / dt > lim.alpha * (1 + 1e-3))
      ++f.over_accel;
  }
  f.fault = r.summary.outcome == "fault";
  return f;
}

/// Check every property of faults_of() (with the scene named by the caller's INFO).
inline void check_run(const Scenario& sc, const RunResult& r) {
  const RunFaults f = faults_of(sc, r);
  INFO("outcome " << r.summary.outcome << " " << r.summary.fault << "; worst command v " << f.worst_v << " w "
                  << f.worst_w);
  CHECK_FALSE(f.fault);
  CHECK(f.non_finite == 0);
  CHECK(f.over_speed == 0);
  CHECK(f.over_accel == 0);
  CHECK(std::isfinite(r.summary.path_length));
  CHECK(std::isfinite(r.summary.min_clearance));
}

}  // namespace ramp::sim::test
