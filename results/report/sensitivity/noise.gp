set terminal pngcairo size 900,500 noenhanced
set output 'noise.png'
set title 'Energy-optimal catch with a moving catch point: the ball estimator noise'
set logscale x
set grid
set xlabel 'camera noise per axis [mm]'
set ylabel 'caught share'
set yrange [0:1.05]
set y2label 'E [s]'
set ytics nomirror
set y2tics
set key outside below
plot 'noise.dat' using 1:2 with linespoints pt 7 title 'caught share', \
     '' using 1:3:4:5 axes x1y2 with yerrorlines pt 5 title 'E: median and range'
