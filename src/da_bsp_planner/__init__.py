"""Python side of da_bsp_planner: plots and evaluation over the C++ core's outputs."""
