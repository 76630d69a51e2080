# Plots of the grid-size sweep: gnuplot -e "dir='results/grid_size'" results/grid_size/plots.gp
load "results/sweep_common.gp"
solvers = "ipopt nlopt ceres reachability ipm"
file = dir."/results.csv"
if (!exists("what")) what = "reference path"
if (!exists("name")) name = "grid_size"
do for [limits in "peak holding"] {
  set output dir."/".name."_".limits.".png"
  set multiplot layout 2,2 title "Grid size, ".what.", ".limits." torque limits (verified optima only)"
  set xlabel "N (grid points)"
  set logscale x
  set title "time-optimal duration T"
  set ylabel "T [s]"
  plot for [s in solvers] file using (column("N")):(row(s, "time", limits) && ok(0) ? column("duration_s") : NaN) \
       with linespoints title s
  set title "energy-optimal normalized energy E"
  set ylabel "E [s]"
  plot for [s in "ipopt nlopt ceres ipm"] file using (column("N")):(row(s, "energy", limits) && ok(0) ? column("energy") : NaN) \
       with linespoints title s
  set title "solve time, time-optimal"
  set ylabel "solve [ms]"
  set logscale y
  plot for [s in solvers] file using (column("N")):(row(s, "time", limits) ? column("solve_ms") : NaN) \
       with linespoints title s
  set title "solve time, energy-optimal"
  plot for [s in "ipopt nlopt ceres ipm"] file using (column("N")):(row(s, "energy", limits) ? column("solve_ms") : NaN) \
       with linespoints title s
  unset logscale y
  unset multiplot
}
