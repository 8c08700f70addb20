# Olin College academic centre, 1st floor (long corridors), from ../shared/data: the map of the real
# bag recordings/macfirst_floor_take_2.bag.
frame: map
laser_height: 0.3
scene_size: 4.0
max_distance: 2.0
floors:
  - {name: mac1, elevation: 0.0, map: "${DA_BSP_SHARED_DATA}/maps/mac_1st_floor_final.yaml"}
