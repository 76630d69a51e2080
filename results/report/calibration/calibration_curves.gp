set terminal pngcairo size 900,550 noenhanced
set output 'calibration_curves.png'
set grid
set logscale x
set xlabel 'torque-limit scale alpha'; set ylabel 'time-optimal T [s], T_catch free'
set key top right
set title "T(alpha) on the report's ball: ladder and Brent solves; dashed: the report's 0.376 s"
set arrow from graph 0, first 0.3760 to graph 1, first 0.3760 nohead dt 2 lc rgb 'black'
plot 'calibration_curves.dat' index 0 using 1:2 with linespoints pt 7 ps 0.7 title 'defaults;holding', \
     'calibration_curves.dat' index 1 using 1:2 with linespoints pt 7 ps 0.7 title 'defaults;peak', \
     'calibration_curves.dat' index 2 using 1:2 with linespoints pt 7 ps 0.7 title 'report;holding', \
     'calibration_curves.dat' index 3 using 1:2 with linespoints pt 7 ps 0.7 title 'report;peak'
