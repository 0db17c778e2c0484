name: t
world: {size: [4, 4]}
robot: {start: [1, 1, 0], goal: [3, 3]}
obstacles:
  - {name: a, start: [1.2, 1, 0]}
  - {name: a, start: [9, 9, 0], static: true, script: [{wait: 1}]}
  - name: b
    start: [3, 1, 0]
    script:
      - {wait: 1, stop: 2}
      - stop: never
      - goto: {points: [], speed: 0}
      - s_motion: {speed: [0.3, 0.2], rate: [-1, 1], switch: [0, 3], time: 1}
