# Torque from the linear interpolation against the NLP's own (midpoint) torque.
set terminal pngcairo size 900,700
set output 'torque_interpolation_vs_nlp.png'
set datafile separator ','
set grid
set multiplot layout 2,1
set xlabel 't [s]'; set ylabel 'tau [Nm]'
set title 'Feed-forward torque from linear interpolation (N = 15, Ts = 4 ms)'
plot for [j=1:6] 'n15_ts4/closed_loop.csv' using 't':sprintf('tau_ff%d', j) with lines lc j title sprintf('joint %d', j)
set title 'Torque of the NLP directly (tau at the midpoint of the interval in use)'
plot for [j=1:6] 'n15_ts4/closed_loop.csv' using 't':sprintf('tau_nlp%d', j) with steps lc j title sprintf('joint %d', j)
unset multiplot
