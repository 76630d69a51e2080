set terminal pngcairo size 1200,500 noenhanced
set output 'catch_rates.png'
set multiplot layout 1,2
set grid ytics
set xtics rotate by -20 noenhanced
set xrange [-0.5:8-0.5]
set yrange [0:100]
set key off
set ylabel '[%]'
set title 'Catch rate among catchable throws, Wilson 95 %'
plot 'rates.dat' using 1:3:4:5:xtic(2) with yerrorbars pt 7 ps 1.2 lw 2
set title 'Runs with a failed re-solve (loss of feasibility), Wilson 95 %'
plot 'rates.dat' using 1:6:7:8:xtic(2) with yerrorbars pt 5 ps 1.2 lw 2 lc rgb 'dark-red'
unset multiplot
