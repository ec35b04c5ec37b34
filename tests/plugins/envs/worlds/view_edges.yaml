# Four 2 m boxes 10 m north of a start 20 m up, each centred just outside the 90° view —
# left, right, above, below — with a corner reaching into it.
size: [200, 200]
start: [0, 0, -20]
destination: [60, 0, -20]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: wall, position: [10, -10.5, -20], size: [2, 2, 2]}
  - {shape: box, kind: wall, position: [10, 10.5, -20], size: [2, 2, 2]}
  - {shape: box, kind: wall, position: [10, 0, -30.5], size: [2, 2, 2]}
  - {shape: box, kind: wall, position: [10, 0, -9.5], size: [2, 2, 2]}
