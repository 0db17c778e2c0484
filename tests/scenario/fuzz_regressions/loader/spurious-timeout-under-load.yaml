name: t
world: {size: [4, 4]}
robot: {start: [1, 1, 0],k goal: [3, 3]}evade_distance- {name: a, start: [2.21 ,, 0]}
  - {name: a, start: [9,~9, min_control_period0], static: true, script: [{wait: 0}]}
  -obstacle_odomstart: [3, ,1 0]
    script:
      - {wait: 1, stop: 2}
      - stop: never
      - goto: {poi`nts: [], speed: 0}
      - s_motion: {speed: [0.3, 0.2], rate: [-1, 1], switch: [0,:  3], time: 1edge_clearance}
