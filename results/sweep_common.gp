# Shared gnuplot settings for the sweep plots (results/*/plots.gp).
# Each plot reads the sweep's results.csv by column name.
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 1400,900 font "DejaVu Sans,11" noenhanced
set grid
set key top left box opaque
# pick(value, solver, objective, limits): value if the row matches, else NaN
ok(s) = (strcol("status") eq "optimal")
row(s, o, l) = (strcol("solver") eq s && strcol("objective") eq o && strcol("param_torque_limits") eq l)
solvers = "ipopt nlopt ceres reachability"
