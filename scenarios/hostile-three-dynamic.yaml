name: hostile-three-dynamic
description: the paper's simulation (paper-three-dynamic) under every hostile condition at a moderate level
seed: 1
duration: 60
world: {size: [3.5, 3.5]}
robot:
  start: [0.0, 0.0, 0.785398]
  goal: [3.5, 3.5]
obstacles:
  - name: ob1
    start: [3.5, 3.5, -2.356194]
    script:
      - straight: {speed: 0.33, time: 2}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
  - name: ob2
    start: [0.0, 3.5, -0.785398]
    script:
      - wait: 1.5
      - straight: {speed: 0.3, time: 2}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
  - name: ob3
    start: [2.0, 0.0, 2.356194]
    script:
      - wait: 3
      - straight: {speed: 0.3, time: 2}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
planner: {mode: hybrid, population: 3}
hostile:
  dropout: 0.2                  # a sensing cycle in five lost
  latency: 0.2                  # [s] the obstacles' states are 0.2 s old
  noise: {position: 0.03, heading: 0.05, speed: 0.03, turn_rate: 0.05}   # std devs [m, rad, m/s, rad/s]
  halts: {rate: 0.05, time: 2}            # about once in 20 s per obstacle, for 2 s
  reversals: {rate: 0.03, time: 1.5}      # about once in 33 s per obstacle, for 1.5 s
  odometry_jump: {at: 8, dx: 0.1, dy: -0.05, dtheta: 0.05}              # [s, m, m, rad]
