name: bridge-lab
description: >-
  The paper's lab square on real bases over ROS 1: a TurtleBot 2 (Kobuki, kobuki_node) runs the
  planner from one corner to the other; an iRobot Create (create_driver, in namespace create1)
  is the obstacle and broadcasts its odometry. Without robots: ramp sim-ros and ramp bridge on
  this file (sim-ros then drives the Create by the script below).
seed: 1
duration: 60
world: {size: [3.5, 3.5]}
robot:
  shape: {circle: 0.177}   # Kobuki: 354 mm across
  start: [0.0, 0.0, 0.785398]
  goal: [3.5, 3.5]
  limits: {v: 0.33, w: 0.785398}
obstacles:
  - name: create1
    shape: {circle: 0.17}  # Create 2: 340 mm across
    start: [3.5, 3.5, -2.356194]
    script:                # sim-ros only: the real Create moves on its own
      - straight: {speed: 0.33, time: 3}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
planner: {mode: hybrid, population: 3, sensing_hz: 15}
bridge:
  cmd_vel: /mobile_base/commands/velocity  # kobuki_node's minimal.launch
  odom: /odom                              # kobuki_node remaps mobile_base/odom to odom
  obstacle_odom: {create1: /create1/odom}  # create_driver started in namespace create1
  command_hz: 20
  stale_timeout: 0.2
