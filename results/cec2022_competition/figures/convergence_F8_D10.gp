# mhbench figure: mean error at the recording points, F8, D = 10
# Regenerate from this directory: gnuplot convergence_F8_D10.gp   (writes convergence_F8_D10.png and convergence_F8_D10.svg)
reset
if (!exists("outbase")) outbase = 'convergence_F8_D10'
floor = 1e-08  # errors below this are drawn at it (log axis)
clip(y) = (y != y ? NaN : (y > floor ? y : floor))
set datafile missing '?'
set logscale xy
set format y '10^{%L}'
set grid
set title 'F8 (D = 10): ours beside the submitted top three' noenhanced
set xlabel 'Function evaluations'
set ylabel 'Mean error (30 runs)'
set key outside right top vertical
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,650 font ',11'
} else {
    set terminal png size 1000,650
}
set output outbase.'.png'
plot 'convergence_F8_D10.dat' index 0 using 1:(clip($2)) with linespoints lw 2 pt 1 dt 2 lc rgb '#404040' title 'NL-SHADE-LBC (submitted)' noenhanced, \
     'convergence_F8_D10.dat' index 1 using 1:(clip($2)) with linespoints lw 2 pt 2 dt 2 lc rgb '#808080' title 'EA4eigN100_10 (submitted)' noenhanced, \
     'convergence_F8_D10.dat' index 2 using 1:(clip($2)) with linespoints lw 2 pt 3 dt 2 lc rgb '#b0b0b0' title 'NL-SHADE-RSP-MID (submitted)' noenhanced, \
     'convergence_F8_D10.dat' index 3 using 1:(clip($2)) with linespoints lw 3 pt 4 lc rgb '#1f77b4' title 'AHA' noenhanced, \
     'convergence_F8_D10.dat' index 4 using 1:(clip($2)) with linespoints lw 3 pt 5 lc rgb '#d62728' title 'AROA' noenhanced, \
     'convergence_F8_D10.dat' index 5 using 1:(clip($2)) with linespoints lw 3 pt 6 lc rgb '#2ca02c' title 'DCS' noenhanced, \
     'convergence_F8_D10.dat' index 6 using 1:(clip($2)) with linespoints lw 3 pt 7 lc rgb '#ff7f0e' title 'EA4eig-repair' noenhanced, \
     'convergence_F8_D10.dat' index 7 using 1:(clip($2)) with linespoints lw 3 pt 8 lc rgb '#9467bd' title 'EA4eig' noenhanced, \
     'convergence_F8_D10.dat' index 8 using 1:(clip($2)) with linespoints lw 3 pt 9 lc rgb '#8c564b' title 'EEFO' noenhanced, \
     'convergence_F8_D10.dat' index 9 using 1:(clip($2)) with linespoints lw 3 pt 10 lc rgb '#e377c2' title 'EO' noenhanced, \
     'convergence_F8_D10.dat' index 10 using 1:(clip($2)) with linespoints lw 3 pt 11 lc rgb '#17becf' title 'GKSO' noenhanced, \
     'convergence_F8_D10.dat' index 11 using 1:(clip($2)) with linespoints lw 3 pt 12 lc rgb '#bcbd22' title 'LSHADE' noenhanced, \
     'convergence_F8_D10.dat' index 12 using 1:(clip($2)) with linespoints lw 3 pt 13 lc rgb '#7f7f7f' title 'LSHADE_SPACMA' noenhanced, \
     'convergence_F8_D10.dat' index 13 using 1:(clip($2)) with linespoints lw 3 pt 1 lc rgb '#1f77b4' title 'LSHADE_cnEpSin-repair' noenhanced, \
     'convergence_F8_D10.dat' index 14 using 1:(clip($2)) with linespoints lw 3 pt 2 lc rgb '#d62728' title 'LSHADE_cnEpSin' noenhanced, \
     'convergence_F8_D10.dat' index 15 using 1:(clip($2)) with linespoints lw 3 pt 3 lc rgb '#2ca02c' title 'MSA' noenhanced, \
     'convergence_F8_D10.dat' index 16 using 1:(clip($2)) with linespoints lw 3 pt 4 lc rgb '#ff7f0e' title 'NL-SHADE-LBC-mhbench' noenhanced, \
     'convergence_F8_D10.dat' index 17 using 1:(clip($2)) with linespoints lw 3 pt 5 lc rgb '#9467bd' title 'NL-SHADE-RSP-MID-mhbench' noenhanced, \
     'convergence_F8_D10.dat' index 18 using 1:(clip($2)) with linespoints lw 3 pt 6 lc rgb '#8c564b' title 'S-LSHADE-DP' noenhanced, \
     'convergence_F8_D10.dat' index 19 using 1:(clip($2)) with linespoints lw 3 pt 7 lc rgb '#e377c2' title 'SiMIDCS' noenhanced
set terminal svg size 1000,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
