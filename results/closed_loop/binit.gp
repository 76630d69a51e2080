# First-step error against b_init: the time series for 2.5 and 3, and the sweep.
set terminal pngcairo size 900,500
set datafile separator ','
set grid
set output 'binit_first_steps.png'
set xlabel 't [s]'; set ylabel 'joint 5 velocity error [rad/s]'
set title 'First steps, b_init = 2.5 vs 3'
set xrange [0:0.08]
plot 'binit_2.5/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_{init} = 2.5', \
     'binit_3/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_{init} = 3', \
     'binit_0/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_{init} = 0 (from the state)'
set output 'binit_sweep.png'
set datafile separator whitespace
set xrange [*:*]
set xlabel 'b_{init} [1/s^2]'; set ylabel '|joint 5 velocity error| [rad/s]'
set title 'First-step and largest error against b_init'
plot 'binit_sweep.dat' using 1:2 with linespoints title 'first step', \
     'binit_sweep.dat' using 1:3 with linespoints title 'largest over the run'
