set terminal pngcairo size 1000,750 noenhanced
set output 'moving_catch_point.png'
set datafile separator ','
set grid
set multiplot layout 2,1
set xlabel 't [s]'; set ylabel 'q [rad]'
set title 'Moving catch point: q (solid) and q_ref (dashed)'
plot for [j=1:6] 'moving/closed_loop.csv' using 't':sprintf('q%d', j) with lines lc j title sprintf('q%d', j), \
     for [j=1:6] 'moving/closed_loop.csv' using 't':sprintf('q_ref%d', j) with lines dt 2 lc j notitle
set ylabel 's'
set title 's_now; each reset to 0 is a path regeneration'
plot 'moving/closed_loop.csv' using 't':'s_now' with lines title 's_now', \
     'moving/closed_loop.csv' using 't':'s_estimated' with lines dt 2 title 's estimated'
unset multiplot
