# mhbench figure: mean error against function evaluations, F7, D = 10
# Regenerate from this directory: gnuplot convergence_F7_D10.gp   (writes convergence_F7_D10.png and convergence_F7_D10.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'convergence_F7_D10'
floor = 1e-08  # errors below this are drawn at it (log axis); missing values stay missing
clip(y) = (y != y ? NaN : (y > floor ? y : floor))
set datafile missing '?'
set logscale y
set format y '10^{%L}'
set grid
set title 'F7 (D = 10): mean error over the runs' noenhanced
set xlabel 'Function evaluations'
set ylabel 'Mean error'
set key outside right top vertical
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,650 font ',11'
} else {
    set terminal png size 1000,650
}
set output outbase.'.png'
plot 'convergence_F7_D10.dat' index 0 using 1:(clip($2)) with linespoints lw 2 pt 1 dt 1 pi 4 title 'GKSO-100-iterations' noenhanced
set terminal svg size 1000,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
