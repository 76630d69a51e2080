set terminal pngcairo size 900,500 noenhanced
set output 'feasibility_vs_n.png'
set grid
set xlabel 'N (grid points)'; set ylabel 'least duration T_min [s]'
set key bottom right
set title 'Report ball: exact least duration against N (filled: feasible), and T_catch'
plot 'feasibility_vs_n.dat' using 1:3 with linespoints pt 7 title 'peak limits', \
     '' using 1:5 with linespoints pt 5 title 'holding limits', \
     0.460631 with lines dt 2 lw 2 title 'T_catch'
