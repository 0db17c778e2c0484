name: bridge-lab-ros2
description: >-
  The paper's lab square on real bases over ROS 2 (ramp bridge --ros 2): an iRobot Create 3 (or
  the Create 3 base of a TurtleBot 4) in namespace robot1 runs the planner from one corner to
  the other; a second Create 3 in namespace robot2 is the obstacle and broadcasts its odometry.
  Both publish /odom with the sensor-data QoS, at 20 Hz. Without robots: ramp sim-ros --ros 2
  and ramp bridge --ros 2 on this file (sim-ros then drives robot2 by the script below).
seed: 1
duration: 60
world: {size: [3.5, 3.5]}
robot:
  shape: {circle: 0.171}   # Create 3: 342 mm across
  start: [0.0, 0.0, 0.785398]
  goal: [3.5, 3.5]
  limits: {v: 0.3, w: 0.785398}  # the Create 3 drives at most 0.306 m/s with its safety features on
obstacles:
  - name: robot2
    shape: {circle: 0.171}
    start: [3.5, 3.5, -2.356194]
    script:                # sim-ros only: the real robot2 moves on its own
      - straight: {speed: 0.3, time: 3}
      - s_motion: {speed: [0.25, 0.3], rate: [0.64, 0.8], switch: [2, 3], time: 40}
planner: {mode: hybrid, population: 3, sensing_hz: 15}
bridge:
  cmd_vel: /robot1/cmd_vel                 # geometry_msgs/Twist, as the Create 3 takes it
  odom: /robot1/odom
  obstacle_odom: {robot2: /robot2/odom}
  cmd_type: twist
  odom_qos: sensor_data                    # the Create 3 publishes /odom best effort
  command_hz: 20
  stale_timeout: 0.3                       # 6 odometry periods at 20 Hz: room for a lost message on Wi-Fi
  sim_odom_hz: 20                          # sim-ros publishes as often as a Create 3
