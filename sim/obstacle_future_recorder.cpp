#include "sim/obstacle_future_recorder.hpp"

#include "sim/plant.hpp"

namespace ramp::sim {

namespace {
constexpr double kTimeEps = 1e-9;  ///< [s]
}  // namespace

std::shared_ptr<const planner::ObstacleFuture> record_obstacle_future(const Scenario& sc) {
  PlantOptions opt;
  opt.robot_body = false;
  opt.motion_error = false;
  Plant plant(sc, opt);
  auto f = std::make_shared<planner::ObstacleFuture>();
  f->dt = plant.dt();
  const int n = plant.body_count() - 1;
  for (int i = 1; i <= n; ++i) f->footprints.push_back(plant.world().footprint(i));
  f->poses.reserve(static_cast<std::size_t>(sc.duration / plant.dt() + 2.0) * n);
  auto record = [&] {
    for (int i = 1; i <= n; ++i) f->poses.push_back(plant.kinematics(i).pose);
    ++f->step_count;
  };
  record();
  while (plant.time() < sc.duration - kTimeEps) {  // the steps of a run: until Plant::ended()'s timeout
    plant.step(Twist{});
    record();
  }
  return f;
}

}  // namespace ramp::sim
