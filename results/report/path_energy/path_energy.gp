set terminal pngcairo size 1300,950 noenhanced
set output 'path_energy.png'
set multiplot layout 2,1
set grid
set datafile missing 'NaN'
set xtics rotate by -35 font ',9'
set xrange [-0.6:17-0.4]
set bmargin 9
set title 'Energy-optimal E along each path over the throws, against the cubic [0.5, 1.5] (1 = the cubic)'
set ylabel 'E / E_cubic'
set logscale y
plot 'ratios.dat' using ($1 + 0.25 * (rand(0) - 0.5)):2 with points pt 7 ps 0.5 title 'one throw', \
     'per_path.dat' using 1:2:xtic(3) with points pt 9 ps 2.2 lc rgb 'black' title 'median', \
     1 with lines dt 2 lc rgb 'gray40' notitle
unset logscale y
set title "The report's ball: energy-optimal E and T per path"
set ylabel 'E [s]'
set y2label 'T [s]'
set key outside right top
set ytics nomirror
set y2tics
set style fill solid 0.6
set boxwidth 0.6
set yrange [0:*]
set y2range [0:*]
plot 'report_ball.dat' using 1:2:xtic(4) with boxes title 'E', '' using 1:3 axes x1y2 with points pt 5 ps 1.4 title 'T'
unset multiplot
