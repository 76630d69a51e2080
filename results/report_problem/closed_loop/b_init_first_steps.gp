set terminal pngcairo size 1000,500 noenhanced
set output 'b_init_first_steps.png'
set datafile separator ','
set xrange [0:0.06]
set xlabel 't [s]'; set ylabel 'joint 5 velocity error [rad/s]'
set title 'First steps: joint 5 velocity error against the first solve b_init'
set grid
plot 'n15_ts4/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_init from the state (0)', \
     'binit_2.5/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_init = 2.5', \
     'binit_3/closed_loop.csv' using 't':'qd_err5' with linespoints title 'b_init = 3'
