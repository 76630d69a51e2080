# 100 random catchable throws: how much of T_catch each optimum uses, and
# the energy of time- against energy-optimal motion, per throw.
load "results/sweep_common.gp"
file = dir."/results.csv"
set output dir."/random_catch_points.png"
set multiplot layout 2,2 title "100 random catch points (Ipopt, verified optima)"
do for [limits in "peak holding"] {
  set title "T / T_catch, ".limits." limits"
  set xlabel "throw (ball.random_seed)"
  set ylabel "T / T_catch"
  set yrange [0:1.1]
  plot file using (column("param_ball.random_seed")):(row("ipopt", "energy", limits) && ok(0) ? column("duration_s") / column("t_catch") : NaN) \
         with points pt 7 ps 0.6 title "energy-optimal", \
       file using (column("param_ball.random_seed")):(row("ipopt", "time", limits) && ok(0) ? column("duration_s") / column("t_catch") : NaN) \
         with points pt 5 ps 0.6 title "time-optimal", 1 with lines dt 2 lc rgb "black" title "T = T_catch"
  set autoscale y
}
do for [limits in "peak holding"] {
  set title "normalized energy E, ".limits." limits"
  set ylabel "E [s]"
  set logscale y
  plot file using (column("param_ball.random_seed")):(row("ipopt", "energy", limits) && ok(0) ? column("energy") : NaN) \
         with points pt 7 ps 0.6 title "energy-optimal", \
       file using (column("param_ball.random_seed")):(row("ipopt", "time", limits) && ok(0) ? column("energy") : NaN) \
         with points pt 5 ps 0.6 title "time-optimal"
  unset logscale y
}
unset multiplot
