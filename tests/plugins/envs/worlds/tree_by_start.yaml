# A tree's crown, a sphere 2 m across, 5 m east of the start at its altitude: inside the
# disc a start_jitter of 5 m draws starts from.
size: [200, 200]
start: [0, 0, -5]
destination: [60, 0, -5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: sphere, kind: foliage, position: [0, 5, -5], size: [2, 2, 2]}
