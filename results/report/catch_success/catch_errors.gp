set terminal pngcairo size 900,550 noenhanced
set output 'catch_errors.png'
set grid
set logscale x
set key bottom right noenhanced
set xlabel 'distance of the tool from the ball at its arrival [mm]'
set ylabel 'fraction of runs'
set title 'Position error at T_catch; dashed: the 20 mm catch radius' noenhanced
set arrow from 20, graph 0 to 20, graph 1 nohead dt 2 lc rgb 'black'
plot 'errors.dat' index 0 using 1:2 with steps lw 2 title 'time', \
     'errors.dat' index 1 using 1:2 with steps lw 2 title 'energy', \
     'errors.dat' index 2 using 1:2 with steps lw 2 title 'time_energy_0.5', \
     'errors.dat' index 3 using 1:2 with steps lw 2 title 'time_energy_3', \
     'errors.dat' index 4 using 1:2 with steps lw 2 title 'time_energy_20', \
     'errors.dat' index 5 using 1:2 with steps lw 2 title 'energy_report_loop', \
     'errors.dat' index 6 using 1:2 with steps lw 2 title 'energy_1khz', \
     'errors.dat' index 7 using 1:2 with steps lw 2 title 'time_1khz'
