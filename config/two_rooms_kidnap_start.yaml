# The start of test/bags/two_rooms_kidnap.bag: the robot in the corridor at (3.0, 1.8), facing +x,
# known to 0.2 m. The bag then teleports it into office_b, which its odometry does not see.
initial_components:
  - {x: 3.0, y: 1.8, yaw: 0.0, floor: 0, sigma_xy: 0.2, sigma_yaw: 0.1, weight: 1.0}
