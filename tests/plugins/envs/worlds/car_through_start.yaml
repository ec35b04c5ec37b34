# A box that drives through the start at 5 m/s, from 20 m west: it hits a drone hovering
# there 3.75 s in, when their sides meet.
size: [200, 200]
start: [0, 0, -5]
destination: [60, 0, -5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: car, size: [2, 2, 2], path: {speed: 5, waypoints: [[0, -20, -5], [0, 20, -5]]}}
