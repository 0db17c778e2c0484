name: t
world: {size: [4, 4]}
robot: {start: [1, 1, 0], goal: [3, 3]}
a0: &a [x, x, x]
a1: &b [*a, *a, *a]
a2: [*b, *b, *b]
