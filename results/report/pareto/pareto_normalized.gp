set terminal pngcairo size 1400,560 noenhanced
set output 'pareto_normalized.png'
set grid
set key top right font ',9'
set multiplot layout 1,2
set xlabel 'T / T_min'; set ylabel 'E / E_min'
set title 'Pareto front, reference (normalized; report: stars)'
plot 'pareto_points.dat' index 0 using 3:4 with linespoints lc 1 pt 6 title 'peak, safe', '' index 1 using 3:4 with points lc 1 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 2 using 3:4 with linespoints lc 2 pt 6 title 'peak, midpoint', '' index 3 using 3:4 with points lc 2 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 4 using 3:4 with linespoints lc 3 pt 6 title 'holding, safe', '' index 5 using 3:4 with points lc 3 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 6 using 3:4 with linespoints lc 4 pt 6 title 'holding, midpoint', '' index 7 using 3:4 with points lc 4 pt 7 ps 0.6 notitle, \
     '-' using 1:2 with points pt 3 ps 2.5 lc rgb 'black' title 'report (0.376 s, 0.575 s)'
1 1.47
1.529 1
e
unset arrow; unset label
set title 'Pareto front, report_ball (normalized; report: stars)'
plot 'pareto_points.dat' index 8 using 3:4 with linespoints lc 1 pt 6 title 'peak, safe', '' index 9 using 3:4 with points lc 1 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 10 using 3:4 with linespoints lc 2 pt 6 title 'peak, midpoint', '' index 11 using 3:4 with points lc 2 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 12 using 3:4 with linespoints lc 3 pt 6 title 'holding, safe', '' index 13 using 3:4 with points lc 3 pt 7 ps 0.6 notitle, \
     'pareto_points.dat' index 14 using 3:4 with linespoints lc 4 pt 6 title 'holding, midpoint', '' index 15 using 3:4 with points lc 4 pt 7 ps 0.6 notitle, \
     '-' using 1:2 with points pt 3 ps 2.5 lc rgb 'black' title 'report (0.376 s, 0.575 s)'
1 1.47
1.529 1
e
unset arrow; unset label
unset multiplot
