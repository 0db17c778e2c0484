name: warehouse-aisle
description: a walled 6 x 3 aisle, two carts crossing, a parked pallet
seed: 1
duration: 80
world: {size: [6, 3], walls: true}
robot: {start: [0.5, 1.5, 0.0], goal: [5.5, 1.5]}
obstacles:
  - name: pallet
    shape: {box: [0.6, 0.4]}
    start: [3.0, 1.2, 0.0]
    static: true
  - name: cart1
    start: [2.0, 2.6, -1.5708]
    script:
      - wait: 2
      - straight: {speed: 0.25, time: 6}
      - s_motion: {speed: [0.2, 0.3], rate: [0.5, 0.8], switch: [2, 3], time: 30}
  - name: cart2
    start: [4.5, 0.4, 1.5708]
    script:
      - straight: {speed: 0.3, time: 5}
      - wait: 3
      - straight: {speed: -0.2, time: 4}
