set terminal pngcairo size 1400,560 noenhanced
set output 'pareto_fronts.png'
set grid
set key top right font ',9'
set multiplot layout 1,2
set xlabel 'duration T [s]'; set ylabel 'normalized energy E [s]'
set title 'Pareto front, reference (lines: epsilon constraint, points: weighted sums)'
plot 'pareto_points.dat' index 0 using 1:2 with linespoints lc 1 pt 6 title 'peak, safe', '' index 1 using 1:2 with points lc 1 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 2 using 1:2 with linespoints lc 2 pt 6 title 'peak, midpoint', '' index 3 using 1:2 with points lc 2 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 4 using 1:2 with linespoints lc 3 pt 6 title 'holding, safe', '' index 5 using 1:2 with points lc 3 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 6 using 1:2 with linespoints lc 4 pt 6 title 'holding, midpoint', '' index 7 using 1:2 with points lc 4 pt 7 ps 0.6 notitle
unset arrow; unset label
set title 'Pareto front, report_ball (lines: epsilon constraint, points: weighted sums)'
set arrow from 0.4606, graph 0 to 0.4606, graph 1 nohead dt 2
set label 'ball T_catch' at 0.4606, graph 0.95 right offset -0.5,0
plot 'pareto_points.dat' index 8 using 1:2 with linespoints lc 1 pt 6 title 'peak, safe', '' index 9 using 1:2 with points lc 1 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 10 using 1:2 with linespoints lc 2 pt 6 title 'peak, midpoint', '' index 11 using 1:2 with points lc 2 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 12 using 1:2 with linespoints lc 3 pt 6 title 'holding, safe', '' index 13 using 1:2 with points lc 3 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 14 using 1:2 with linespoints lc 4 pt 6 title 'holding, midpoint', '' index 15 using 1:2 with points lc 4 pt 7 ps 0.6 notitle
unset arrow; unset label
unset multiplot
