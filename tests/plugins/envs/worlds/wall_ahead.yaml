# A wall whose near face is 10 m north of the start, facing it, 60 m wide and 40 m tall,
# with the destination behind it.
size: [200, 200]
start: [0, 0, -5]
destination: [40, 0, -5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: wall, position: [10.5, 0, -20], size: [1, 60, 40]}
