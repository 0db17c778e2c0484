#pragma once
// The Box2D world of a scenario: zero gravity, top-down, a fixed step. Body 0 is the robot,
// bodies 1..n the scenario's obstacles in order; walls and the world's edge are extra static
// bodies. Each moving body is a differential drive: impulses take it toward its commanded
// forward speed and turn rate within its acceleration limits, and an impulse cancels its
// sideways velocity (the rolling constraint) except while it touches something, so contacts
// push bodies physically.

#include <memory>
#include <string>
#include <vector>

#include "planner/types.hpp"
#include "sim/diff_drive.hpp"
#include "sim/plant_options.hpp"
#include "sim/scenario/scenario.hpp"

class b2World;
class b2Body;

namespace ramp::sim {

/// Ground truth of one body.
struct BodyKinematics {
  Pose pose;            ///< theta wrapped to (-pi, pi]
  double v{0.0};        ///< forward speed, body frame [m/s]
  double w{0.0};        ///< turn rate [rad/s]
  double lateral{0.0};  ///< sideways speed, body frame, + to the left [m/s]
};

/// A contact of the robot with another body that began during a step.
struct Contact {
  double t{0.0};      ///< sim time at the end of the step [s]
  int other{-1};      ///< body index, or -1 for a wall or the world's edge
  std::string name;   ///< other body's name ("wall", "edge" for static boundaries)
};

class World {
 public:
  explicit World(const Scenario& scenario, const PlantOptions& options = {});
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  /// Scenario bodies: the robot and the obstacles.
  int body_count() const { return static_cast<int>(bodies_.size()); }
  const std::string& name(int i) const { return bodies_[i].name; }
  bool is_static(int i) const { return bodies_[i].is_static; }
  const Footprint& footprint(int i) const { return bodies_[i].footprint; }
  BodyKinematics kinematics(int i) const;
  /// True when body i touches any other body.
  bool in_contact(int i) const;

  /// One physics step of length dt(): commands[i] for every scenario body (static ones ignored).
  void step(const std::vector<Twist>& commands);
  double dt() const { return dt_; }
  double time() const { return time_; }
  long steps() const { return steps_; }

  /// Contacts of the robot that began in the last step.
  const std::vector<Contact>& robot_contacts() const { return new_contacts_; }
  /// Smallest distance between the robot's footprint and any other body's footprint now
  /// (0 when touching) [m].
  double robot_clearance() const;

  class ContactListener;

 private:
  struct Body {
    std::string name;
    b2Body* body{nullptr};
    bool is_static{false};
    Footprint footprint;
    std::unique_ptr<DiffDrive> drive;  ///< null for static bodies
    double v{0.0}, w{0.0};             ///< drive state before the step
  };

  void add_body(const std::string& name, const Shape& shape, const Pose& start, bool is_static, const Limits& limits,
                double wheel_base, const MotionError& error, Rng rng);
  void add_wall(const std::string& name, double cx, double cy, double hw, double hh);

  std::unique_ptr<b2World> world_;
  std::unique_ptr<ContactListener> listener_;
  std::vector<Body> bodies_;
  std::vector<b2Body*> boundaries_;
  double dt_{0.01};
  double time_{0.0};
  long steps_{0};
  std::vector<Contact> new_contacts_;
};

}  // namespace ramp::sim
