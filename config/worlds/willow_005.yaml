# The Willow Garage building at 0.05 m (1165 x 945 cells), from ../shared/data; for timing and tests.
frame: map
laser_height: 0.3
scene_size: 4.0
max_distance: 2.0
floors:
  - {name: willow, elevation: 0.0, map: "${DA_BSP_SHARED_DATA}/maps/willow-full-0.05.yaml"}
