name: paper-three-dynamic
description: Sec. IV simulation, three obstacles in S-like motion after straight starts, each starting at a different time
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
