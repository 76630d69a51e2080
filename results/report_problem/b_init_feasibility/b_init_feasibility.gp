set terminal pngcairo size 900,500 noenhanced
set output 'b_init_feasibility.png'
set grid
set logscale x
set format x '%g'
set xlabel 'b_init [1/s^2]'; set ylabel 'least duration T_min [s]'
set key bottom left
set title 'Report ball, N = 50: exact least duration against b_init; dotted: upper ends of K_0'
set arrow from 1445, graph 0 to 1445, graph 1 nohead dt 3
set arrow from 399.3, graph 0 to 399.3, graph 1 nohead dt 3
plot 'b_init_feasibility.dat' using 1:2 with linespoints pt 7 title 'peak limits', \
     '' using 1:3 with linespoints pt 5 title 'holding limits', \
     0.460631 with lines dt 2 lw 2 title 'T_catch'
