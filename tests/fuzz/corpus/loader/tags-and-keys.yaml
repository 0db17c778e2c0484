name: t
seed: !!int 3
? [a, b]
: 1
world: {size: [4, 4], size: [5, 5]}
