# A box that drives across the start heading, 10 m ahead, at 5 m/s: from 20 m west of the
# route, through it at t = 4 s, to 20 m east, and back.
size: [200, 200]
start: [0, 0, -5]
destination: [60, 0, -5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: car, size: [2, 2, 2], path: {speed: 5, waypoints: [[11, -20, -5], [11, 20, -5]]}}
