# The start of the real bag recordings/macfirst_floor_take_2.bag on mac_1st_floor, as global
# localization found it from the first scan (weight 1.00 of 8 hypotheses).
initial_components:
  - {x: 6.88, y: -8.42, yaw: 1.76, floor: 0, sigma_xy: 0.2, sigma_yaw: 0.1, weight: 1.0}
