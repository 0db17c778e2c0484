name: paper-one-dynamic
description: >-
  Sec. IV, the case with one dynamic obstacle: it starts at the robot's goal corner, drives
  straight at the robot for 3 s (as the paper's first obstacle does) and then moves S-like.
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
      - straight: {speed: 0.33, time: 3}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
planner: {mode: hybrid, population: 3}
