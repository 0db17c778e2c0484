name: paper-two-dynamic-one-static
description: >-
  Sec. IV and Fig. 6: a static obstacle in the middle of the straight line from start to goal,
  and two dynamic obstacles that, after a small delay, drive straight for 2 s and then S-like,
  as in the three-obstacle case.
seed: 1
duration: 60
world: {size: [3.5, 3.5]}
robot:
  start: [0.0, 0.0, 0.785398]
  goal: [3.5, 3.5]
obstacles:
  - name: static1
    start: [1.75, 1.75, 0.0]
    static: true
  - name: ob1
    start: [0.0, 3.5, -0.785398]
    script:
      - wait: 1
      - straight: {speed: 0.3, time: 2}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
  - name: ob2
    start: [2.0, 0.0, 2.356194]
    script:
      - wait: 1.5
      - straight: {speed: 0.3, time: 2}
      - s_motion: {speed: [0.28, 0.33], rate: [0.64, 0.8], switch: [2, 3], time: 40}
planner: {mode: hybrid, population: 3}
