# look_alike_kidnap.test: the robot known to 0.2 m on floor1, in the corridor at (3, 0) facing +x.
initial_components:
  - {x: 3.0, y: 0.0, yaw: 0.0, floor: 0, sigma_xy: 0.2, sigma_yaw: 0.1, weight: 1.0}
