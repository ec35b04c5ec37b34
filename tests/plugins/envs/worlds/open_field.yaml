# Grass and sky, nothing else: for flight tests. The destination is far enough north
# that no test flight reaches it.
size: [600, 600]
start: [0, 0, -5]
destination: [250, 0, -5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [1000, 1000, 1]}
