set terminal pngcairo size 900,500 noenhanced
set output 'time_constraint_activity.png'
set grid
set xlabel 'throw (random seed)'; set ylabel 'energy-optimal T / T_catch'
set yrange [0:1.1]
set title 'Energy optimum: share of T_catch used per random throw (1 = constraint active)'
plot 'activity.dat' using 1:(strcol(2) eq 'peak' ? $3 : NaN) with points pt 7 title 'peak limits', \
     '' using 1:(strcol(2) eq 'holding' ? $3 : NaN) with points pt 5 title 'holding limits', \
     1 with lines dt 2 notitle
