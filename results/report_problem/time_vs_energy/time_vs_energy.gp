set terminal pngcairo size 800,550 noenhanced
set output 'time_vs_energy.png'
set grid
set xlabel 'duration T [s]'; set ylabel 'normalized energy E [s]'
set key top right
set title "Time- and energy-optimal motion: ours (peak, holding limits) and the report's"
set offsets 0.05, 0.05, 0.05, 0.05
plot 'time_vs_energy.dat' using 2:3:1 with labels point pt 7 ps 2 offset char 1,1 title 'time-optimal', \
     '' using 4:5:1 with labels point pt 9 ps 2 offset char 1,1 title 'energy-optimal'
