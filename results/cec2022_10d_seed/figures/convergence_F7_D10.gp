# mhbench figure: median best-so-far error against function evaluations, F7, D = 10
# Regenerate from this directory: gnuplot convergence_F7_D10.gp   (writes convergence_F7_D10.png and convergence_F7_D10.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'convergence_F7_D10'
shift = 0  # plotted: value - shift (figure_style.hpp: choose_value_axis)
floor = 1e-08  # drawn at the floor when below it (log axis); missing values stay missing
yval(y) = (y != y ? NaN : (y - shift > floor ? y - shift : floor))
set logscale y
set format y '10^{%L}'
set datafile missing '?'
set grid
set title 'F7 (D = 10): median error (band: inter-quartile range) over 30 runs' noenhanced
set xlabel 'Function evaluations'
set ylabel 'Median best-so-far error, log scale' noenhanced
set key outside right top vertical samplen 4 spacing 1.1 noenhanced
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1100,650 font ',11'
} else {
    set terminal png size 1100,650
}
set output outbase.'.png'
plot 'convergence_F7_D10.dat' index 0 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#0b4f9c' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 1 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#d62828' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 2 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#1e8c3a' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 3 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#f28e00' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 4 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#7b2cbf' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 5 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#8b5a2b' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 6 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#e0529c' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 7 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#00a3b4' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 8 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#000000' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 9 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#9a9a00' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 10 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#6fa8dc' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 11 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#7f7f7f' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 12 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#0b4f9c' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 13 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#d62828' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 14 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#1e8c3a' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 15 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#f28e00' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 16 using 1:(yval($3)):(yval($4)) with filledcurves fc rgb '#7b2cbf' fs transparent solid 0.12 noborder notitle, \
     'convergence_F7_D10.dat' index 0 using 1:(yval($2)) with linespoints lw 2 lc rgb '#0b4f9c' dt 1 pt 1 ps 1.1 pi 3 title 'SiMIDCS' noenhanced, \
     'convergence_F7_D10.dat' index 1 using 1:(yval($2)) with linespoints lw 2 lc rgb '#d62828' dt 1 pt 2 ps 1.1 pi 3 title 'DCS' noenhanced, \
     'convergence_F7_D10.dat' index 2 using 1:(yval($2)) with linespoints lw 2 lc rgb '#1e8c3a' dt 1 pt 3 ps 1.1 pi 3 title 'DCS-reference' noenhanced, \
     'convergence_F7_D10.dat' index 3 using 1:(yval($2)) with linespoints lw 2 lc rgb '#f28e00' dt 1 pt 4 ps 1.1 pi 3 title 'LSHADE_cnEpSin' noenhanced, \
     'convergence_F7_D10.dat' index 4 using 1:(yval($2)) with linespoints lw 2 lc rgb '#7b2cbf' dt 1 pt 5 ps 1.1 pi 3 title 'LSHADE_SPACMA' noenhanced, \
     'convergence_F7_D10.dat' index 5 using 1:(yval($2)) with linespoints lw 2 lc rgb '#8b5a2b' dt 1 pt 6 ps 1.1 pi 3 title 'AROA' noenhanced, \
     'convergence_F7_D10.dat' index 6 using 1:(yval($2)) with linespoints lw 2 lc rgb '#e0529c' dt 1 pt 7 ps 1.1 pi 3 title 'EO' noenhanced, \
     'convergence_F7_D10.dat' index 7 using 1:(yval($2)) with linespoints lw 2 lc rgb '#00a3b4' dt 1 pt 8 ps 1.1 pi 3 title 'AHA' noenhanced, \
     'convergence_F7_D10.dat' index 8 using 1:(yval($2)) with linespoints lw 2 lc rgb '#000000' dt 1 pt 9 ps 1.1 pi 3 title 'EEFO' noenhanced, \
     'convergence_F7_D10.dat' index 9 using 1:(yval($2)) with linespoints lw 2 lc rgb '#9a9a00' dt 1 pt 10 ps 1.1 pi 3 title 'GKSO' noenhanced, \
     'convergence_F7_D10.dat' index 10 using 1:(yval($2)) with linespoints lw 2 lc rgb '#6fa8dc' dt 1 pt 11 ps 1.1 pi 3 title 'MSA' noenhanced, \
     'convergence_F7_D10.dat' index 11 using 1:(yval($2)) with linespoints lw 2 lc rgb '#7f7f7f' dt 1 pt 12 ps 1.1 pi 3 title 'LSHADE' noenhanced, \
     'convergence_F7_D10.dat' index 12 using 1:(yval($2)) with linespoints lw 2 lc rgb '#0b4f9c' dt 2 pt 13 ps 1.1 pi 3 title 'LSHADE_cnEpSin-cec2017-schedule' noenhanced, \
     'convergence_F7_D10.dat' index 13 using 1:(yval($2)) with linespoints lw 2 lc rgb '#d62828' dt 2 pt 14 ps 1.1 pi 3 title 'LSHADE_cnEpSin-cec2017-code' noenhanced, \
     'convergence_F7_D10.dat' index 14 using 1:(yval($2)) with linespoints lw 2 lc rgb '#1e8c3a' dt 2 pt 1 ps 1.1 pi 3 title 'LSHADE_SPACMA-cec2017-schedule' noenhanced, \
     'convergence_F7_D10.dat' index 15 using 1:(yval($2)) with linespoints lw 2 lc rgb '#f28e00' dt 2 pt 2 ps 1.1 pi 3 title 'GKSO-100-iterations-cut' noenhanced, \
     'convergence_F7_D10.dat' index 16 using 1:(yval($2)) with linespoints lw 2 lc rgb '#7b2cbf' dt 2 pt 3 ps 1.1 pi 5 title 'GKSO-100-iterations' noenhanced
set terminal svg size 1100,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
