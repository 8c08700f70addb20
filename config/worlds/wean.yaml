# CMU Wean Hall, one floor (long corridors lined with look-alike doors), from ../shared/data: a map made
# at another time than the real log recordings/wean_robotdata1.bag (doors, furniture and people differ).
frame: map
laser_height: 0.3
scene_size: 4.0
max_distance: 2.0
floors:
  - {name: wean, elevation: 0.0, map: "${DA_BSP_SHARED_DATA}/maps/wean.yaml"}
