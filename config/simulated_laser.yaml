# The laser of the package's own simulator (aliased_world_sim, and the bags it recorded): ray-cast on
# the exact map with independent range noise, so every return is independent evidence. Loaded on top
# of da_bsp_planner.yaml by da_bsp_planner.launch with simulated_laser:=true. The value is the one the
# calibrate tool measures on the simulated worlds (README, "Calibrated evidence"); a real laser on a
# real map keeps da_bsp_planner.yaml's tempering. Same as simulatedLaserOptions() in laser_model.h and
# simulatedTrackerOptions() in belief_tracker.h.
effective_beams: 0.0
global_effective_beams: 0.0
unmapped_hit_share: 0.0  # its map is the world: nothing there is unmapped (simulatedLaserOptions())
see_through_tolerance: 0.05  # [m] a see-through here is pose error, not a map that disagrees (beam_model.h)
view_cell: 0.0  # its returns are independent scan after scan too: none counts as seen before (simulatedTrackerOptions())
confirm_weight: 0.0  # its map is the world: a searched belief has nothing a search of a later scan could add (simulatedTrackerOptions())
look_alike_window: 0  # its map is the world: what the scans tell apart is real, no floor under look-alikes (simulatedTrackerOptions())
