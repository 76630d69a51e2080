# Time-optimal against energy-optimal: applied torques normalised by the limits.
set terminal pngcairo size 900,700
set output 'time_vs_energy.png'
set datafile separator ','
set grid
limits = '100 140 45 15 17 6.3'
set multiplot layout 2,1
set xlabel 't [s]'; set ylabel 'tau / tau_max'
set yrange [-1.1:1.1]
set title 'Energy-optimal (ipopt): applied torque'
plot for [j=1:6] 'energy_optimal/closed_loop.csv' using 't':(column(sprintf('tau_applied%d', j))/word(limits, j)) with lines lc j title sprintf('joint %d', j)
set title 'Time-optimal (reachability): applied torque'
plot for [j=1:6] 'time_optimal/closed_loop.csv' using 't':(column(sprintf('tau_applied%d', j))/word(limits, j)) with lines lc j title sprintf('joint %d', j)
unset multiplot
