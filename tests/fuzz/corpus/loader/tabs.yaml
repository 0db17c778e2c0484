name: t
world:
	size: [4, 4]
