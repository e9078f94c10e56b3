# mhbench figure: mean error against function evaluations, F1, D = 10
# Regenerate from this directory: gnuplot convergence_F1_D10.gp   (writes convergence_F1_D10.png and convergence_F1_D10.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'convergence_F1_D10'
floor = 1e-08  # errors below this are drawn at it (log axis); missing values stay missing
clip(y) = (y != y ? NaN : (y > floor ? y : floor))
set datafile missing '?'
set logscale y
set format y '10^{%L}'
set grid
set title 'F1 (D = 10): mean error over the runs' noenhanced
set xlabel 'Function evaluations'
set ylabel 'Mean error'
set key outside right top vertical
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,650 font ',11'
} else {
    set terminal png size 1000,650
}
set output outbase.'.png'
plot 'convergence_F1_D10.dat' index 0 using 1:(clip($2)) with linespoints lw 2 pt 1 dt 1 pi 2 title 'SiMIDCS' noenhanced, \
     'convergence_F1_D10.dat' index 1 using 1:(clip($2)) with linespoints lw 2 pt 2 dt 1 pi 2 title 'DCS' noenhanced, \
     'convergence_F1_D10.dat' index 2 using 1:(clip($2)) with linespoints lw 2 pt 3 dt 1 pi 2 title 'DCS-reference' noenhanced, \
     'convergence_F1_D10.dat' index 3 using 1:(clip($2)) with linespoints lw 2 pt 4 dt 1 pi 2 title 'LSHADE_cnEpSin' noenhanced, \
     'convergence_F1_D10.dat' index 4 using 1:(clip($2)) with linespoints lw 2 pt 5 dt 1 pi 2 title 'LSHADE_SPACMA' noenhanced, \
     'convergence_F1_D10.dat' index 5 using 1:(clip($2)) with linespoints lw 2 pt 6 dt 1 pi 2 title 'AROA' noenhanced, \
     'convergence_F1_D10.dat' index 6 using 1:(clip($2)) with linespoints lw 2 pt 7 dt 1 pi 2 title 'EO' noenhanced, \
     'convergence_F1_D10.dat' index 7 using 1:(clip($2)) with linespoints lw 2 pt 8 dt 1 pi 2 title 'AHA' noenhanced, \
     'convergence_F1_D10.dat' index 8 using 1:(clip($2)) with linespoints lw 2 pt 9 dt 2 pi 2 title 'EEFO' noenhanced, \
     'convergence_F1_D10.dat' index 9 using 1:(clip($2)) with linespoints lw 2 pt 10 dt 2 pi 2 title 'GKSO' noenhanced, \
     'convergence_F1_D10.dat' index 10 using 1:(clip($2)) with linespoints lw 2 pt 11 dt 2 pi 2 title 'MSA' noenhanced, \
     'convergence_F1_D10.dat' index 11 using 1:(clip($2)) with linespoints lw 2 pt 12 dt 2 pi 2 title 'LSHADE' noenhanced, \
     'convergence_F1_D10.dat' index 12 using 1:(clip($2)) with linespoints lw 2 pt 13 dt 2 pi 2 title 'LSHADE_cnEpSin-cec2017-schedule' noenhanced, \
     'convergence_F1_D10.dat' index 13 using 1:(clip($2)) with linespoints lw 2 pt 1 dt 2 pi 2 title 'LSHADE_cnEpSin-cec2017-code' noenhanced, \
     'convergence_F1_D10.dat' index 14 using 1:(clip($2)) with linespoints lw 2 pt 2 dt 2 pi 2 title 'LSHADE_SPACMA-cec2017-schedule' noenhanced, \
     'convergence_F1_D10.dat' index 15 using 1:(clip($2)) with linespoints lw 2 pt 3 dt 2 pi 2 title 'GKSO-100-iterations-cut' noenhanced, \
     'convergence_F1_D10.dat' index 16 using 1:(clip($2)) with linespoints lw 2 pt 4 dt 3 pi 4 title 'GKSO-100-iterations' noenhanced
set terminal svg size 1000,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
