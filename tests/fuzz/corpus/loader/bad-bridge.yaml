name: t
world: {size: [4, 4]}
robot: {start: [1, 1, 0], goal: [3, 3]}
obstacles: [{name: ob1, start: [3, 1, 0]}, {name: w, start: [2, 2, 0], static: true}]
bridge: {cmd_vel: odom, node: a/b, obstacle_odom: {w: x, zz: y}, sim_odom_hz: 5000, odom_origin: zero}
sim: {physics_hz: 40}
