# Feasibility lost during operation: runs with a failed re-solve by the
# cause of the first failure, and where (s, time left) the first came.
set terminal pngcairo size 1500,600 font ',10'
set output 'feasibility_in_operation.png'
set multiplot layout 1,2
set title 'Runs with a lost re-solve, by the cause of the first loss'
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.7
set ylabel 'runs'
set xtics rotate by -30 noenhanced
set key top left
set grid ytics
plot 'first_loss_causes.dat' using 3:xtic(2) title 'time', '' using 4 title 'speed', '' using 5 title 'torque', \
     '' using 6 title 'solver'
set title 'First loss: s on the path against the time left before T_catch'
set style data points
set xlabel 's at the first failed solve'; set ylabel 'T_catch - t [s]'
set xtics norotate enhanced
set key top right noenhanced
set xrange [0:1]
set yrange [0:*]
titles = "shipped:time-optimal shipped:energy,time-energy report-problem:time-optimal report-problem:matched-plant"
plot for [i=0:3] 'first_loss_points.dat' using ($1 == i ? $3 : NaN):4 with points pt (i + 4) ps 1.0 \
     title word(titles, i + 1)
unset multiplot
