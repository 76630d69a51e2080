# Plots of the grid-size sweep on the report's ball (same panels as grid_size).
what = "report's ball"
name = "grid_size_ball"
load "results/grid_size/plots.gp"
