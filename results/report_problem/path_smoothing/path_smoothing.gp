set terminal pngcairo size 1000,800 noenhanced
set output 'path_smoothing.png'
set datafile separator ','
set key autotitle columnhead outside right
set grid
set multiplot layout 2,1
set xlabel 's'; set ylabel 'q [rad]'
set title 'Large w_d, w_a: smoothed path (solid) and straight joint line (dashed)'
plot for [j=1:6] 'large_smoothness.csv' using 's':sprintf('q%d', j) with lines lw 2 lc j title sprintf('q%d', j), \
     for [j=1:6] 'large_smoothness.csv' using 's':sprintf('line%d', j) with lines dt 2 lc j notitle
set title 'Large w_g: smoothed path (solid) and straight joint line (dashed)'
plot for [j=1:6] 'large_gravity.csv' using 's':sprintf('q%d', j) with lines lw 2 lc j title sprintf('q%d', j), \
     for [j=1:6] 'large_gravity.csv' using 's':sprintf('line%d', j) with lines dt 2 lc j notitle
unset multiplot
