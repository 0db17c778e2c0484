name: t
world: {size: [4, 4]}
robot: {start: [1, 1, 0], goal: [3, 3]}
planner: {mode: fast, population: 2.5, sensing_hz: 0, exact_footprints: 1}
