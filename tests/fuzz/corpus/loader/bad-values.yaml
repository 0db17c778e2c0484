name: t
world: {size: [4, .nan], walls: yes}
robot:
  shape: {polygon: [[0, 0], [1, 0], [0.2, 0.2], [0, 1]]}
  start: [1, 1, 0]
  goal: [3, 3, 0, 1]
