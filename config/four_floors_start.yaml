# The paper's start state in four_floors: at the elevator, (2, 0) facing +x, on an unknown floor.
initial_components:
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 0, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 1, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 2, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
  - {x: 2.0, y: 0.0, yaw: 0.0, floor: 3, sigma_xy: 0.1, sigma_yaw: 0.05, weight: 0.25}
