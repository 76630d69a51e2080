set terminal pngcairo size 900,600 noenhanced
set output 'tornado.png'
set title 'Energy-optimal catch, plant against model: median change of E over the throws'
set xlabel 'change of the thermal energy E [%]'
set grid x
set style fill solid 0.7
set key bottom right
set yrange [-0.7:*]
plot 'tornado.dat' using (0.5 * $2):1:(0):($2):($1 - 0.35):($1 + 0.35):ytic(4) with boxxyerror lc rgb '#3060c0' title '-10 %', \
     '' using (0.5 * $3):1:(0):($3):($1 - 0.35):($1 + 0.35) with boxxyerror lc rgb '#d04030' title '+10 %'
