# A van on a loop round a block west of a drone hovering 1.5 m above a road: 30 m away it
# drives north at 10 m/s from 40 m south, turns east at t = 4 s into the drone's road, and
# its front (2.25 m ahead of its centre) meets the drone's side (0.235 m from its centre)
# after 27.515 m more, 6.75 s in.
size: [200, 200]
start: [0, 0, -1.5]
destination: [60, 0, -1.5]
start_yaw: 0
bodies:
  - {shape: box, kind: ground, position: [0, 0, 0.5], size: [400, 400, 1]}
  - {shape: box, kind: car, size: [4.5, 1.9, 2.5], path: {speed: 10, waypoints: [[-40, -30, -1.29], [0, -30, -1.29], [0, 30, -1.29], [-40, 30, -1.29]]}}
