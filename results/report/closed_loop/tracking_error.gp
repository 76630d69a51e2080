set terminal pngcairo size 1000,500 noenhanced
set output 'tracking_error.png'
set datafile separator ','
set key autotitle columnhead bottom left
set xlabel 't [s]'; set ylabel 'joint 5 velocity error [rad/s]'
set title 'Tracking error of joint 5, qd5(t + Ts) - qd_ref5'
set grid
plot 'n15_ts4/closed_loop.csv' using 't':'qd_err5' with lines lw 1.5 title 'N = 15, Ts = 4 ms', \
     'n30_ts4/closed_loop.csv' using 't':'qd_err5' with lines lw 1.5 title 'N = 30, Ts = 4 ms', \
     'n15_ts1/closed_loop.csv' using 't':'qd_err5' with lines lw 1.5 lc rgb 'black' title 'N = 15, Ts = 1 ms', \
     'n30_ts1/closed_loop.csv' using 't':'qd_err5' with lines lw 1.5 title 'N = 30, Ts = 1 ms'
