# b_init sensitivity: objective against b_init per backend, with the exact
# feasible interval of b_init from the reachability oracle (shaded).
load "results/sweep_common.gp"
file = dir."/results.csv"
set logscale x
set format x "10^{%L}"
set terminal pngcairo size 1400,900 font "DejaVu Sans,11" enhanced
do for [limits in "peak holding"] {
  # The oracle's K_0 upper end for this limit set (same grid for every cell).
  stats file using (strcol("param_torque_limits") eq limits ? column("oracle_b_init_upper") : NaN) nooutput
  k0 = STATS_max
  set output dir."/b_init_".limits.".png"
  set multiplot layout 2,2 title "b_init sensitivity, reference path, N = 30, ".limits." torque limits" noenhanced
  set xlabel "b_init = s'(0)^2 [1/s^2]" noenhanced
  set object 1 rect from graph 0, graph 0 to first k0, graph 1 fc rgb "#e8f4e8" behind
  set title sprintf("time-optimal T (oracle: feasible for b_init <= %.4g, shaded)", k0) noenhanced
  set ylabel "T [s]"
  plot for [s in solvers] file using (column("b_init")):(row(s, "time", limits) && ok(0) ? column("duration_s") : NaN) \
       with linespoints title s
  set title "energy-optimal E (verified optima)"
  set ylabel "E [s]"
  plot for [s in "ipopt nlopt ceres"] file using (column("b_init")):(row(s, "energy", limits) && ok(0) ? column("energy") : NaN) \
       with linespoints title s
  set title "status: 1 optimal, 0 infeasible, -1 other (time)"
  set ylabel "status"
  set yrange [-1.5:1.5]
  code(x) = (x eq "optimal") ? 1 : ((x eq "infeasible") ? 0 : -1)
  plot for [s in solvers] file using (column("b_init")):(row(s, "time", limits) ? code(strcol("status")) + 0.05 * (s eq "nlopt") - 0.05 * (s eq "ceres") : NaN) \
       with points pt 7 title s
  set title "status (energy)"
  plot for [s in "ipopt nlopt ceres"] file using (column("b_init")):(row(s, "energy", limits) ? code(strcol("status")) + 0.05 * (s eq "nlopt") - 0.05 * (s eq "ceres") : NaN) \
       with points pt 7 title s
  set autoscale y
  unset object 1
  unset multiplot
}
