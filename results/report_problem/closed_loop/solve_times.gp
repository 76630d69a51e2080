set terminal pngcairo size 1000,550 noenhanced
set output 'solve_times.png'
set datafile separator ','
set logscale y
set grid
set key outside right
set xlabel 't [s]'; set ylabel 'solve time per step [ms, CPU]'
set title 'Per-step solve time against the 4 ms sample (dashed)'
set arrow from graph 0, first 4 to graph 1, first 4 nohead dt 2 lw 2
plot 'backend_ceres/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'backend_ceres (ceres)', \
     'backend_conic/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'backend_conic (conic)', \
     'backend_ipm/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'backend_ipm (ipm)', \
     'backend_ipopt/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'backend_ipopt (ipopt)', \
     'backend_nlopt/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'backend_nlopt (nlopt)', \
     'binit_2.5/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'binit_2.5 (reduced)', \
     'binit_3/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'binit_3 (reduced)', \
     'moving/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'moving (reduced)', \
     'n15_ts1/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'n15_ts1 (reduced)', \
     'n15_ts4/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'n15_ts4 (reduced)', \
     'n30_ts1/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'n30_ts1 (reduced)', \
     'n30_ts4/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'n30_ts4 (reduced)', \
     'time_optimal/closed_loop.csv' using 't':(column('solve_ms') > 0 ? column('solve_cpu_ms') : NaN) with points pt 7 ps 0.4 title 'time_optimal (reachability)'
