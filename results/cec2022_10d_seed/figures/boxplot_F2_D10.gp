# mhbench figure: box plots of the final errors, F2, D = 10
# Regenerate from this directory: gnuplot boxplot_F2_D10.gp   (writes boxplot_F2_D10.png and boxplot_F2_D10.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'boxplot_F2_D10'
shift = 0  # plotted: value - shift (figure_style.hpp: choose_value_axis)
floor = 1e-08  # drawn at the floor when below it (log axis); missing values stay missing
yval(y) = (y != y ? NaN : (y - shift > floor ? y - shift : floor))
set logscale y
set format y '10^{%L}'
set datafile missing '?'
set grid
set title 'F2 (D = 10): final errors of the runs' noenhanced
set ylabel 'Final error, log scale' noenhanced
set style data boxplot
set style boxplot outliers pointtype 7
set pointsize 0.6
set style fill solid 0.3 border -1
set boxwidth 0.6
set xrange [0.4:17.600000000000001]
set xtics ('SiMIDCS' 1, 'DCS' 2, 'DCS-reference' 3, 'LSHADE_cnEpSin' 4, 'LSHADE_SPACMA' 5, 'AROA' 6, 'EO' 7, 'AHA' 8, 'EEFO' 9, 'GKSO' 10, 'MSA' 11, 'LSHADE' 12, 'LSHADE_cnEpSin-cec2017-schedule' 13, 'LSHADE_cnEpSin-cec2017-code' 14, 'LSHADE_SPACMA-cec2017-schedule' 15, 'GKSO-100-iterations-cut' 16, 'GKSO-100-iterations' 17) rotate by -35 left noenhanced
set bmargin 11
set rmargin 16
unset key
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,650 font ',11'
} else {
    set terminal png size 1000,650
}
set output outbase.'.png'
plot 'boxplot_F2_D10.dat' using (1):(yval(column(1))) lc rgb '#0b4f9c' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (2):(yval(column(2))) lc rgb '#d62828' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (3):(yval(column(3))) lc rgb '#1e8c3a' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (4):(yval(column(4))) lc rgb '#f28e00' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (5):(yval(column(5))) lc rgb '#7b2cbf' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (6):(yval(column(6))) lc rgb '#8b5a2b' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (7):(yval(column(7))) lc rgb '#e0529c' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (8):(yval(column(8))) lc rgb '#00a3b4' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (9):(yval(column(9))) lc rgb '#000000' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (10):(yval(column(10))) lc rgb '#9a9a00' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (11):(yval(column(11))) lc rgb '#6fa8dc' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (12):(yval(column(12))) lc rgb '#7f7f7f' dt 1 lw 1.2, \
     'boxplot_F2_D10.dat' using (13):(yval(column(13))) lc rgb '#0b4f9c' dt 2 lw 1.2, \
     'boxplot_F2_D10.dat' using (14):(yval(column(14))) lc rgb '#d62828' dt 2 lw 1.2, \
     'boxplot_F2_D10.dat' using (15):(yval(column(15))) lc rgb '#1e8c3a' dt 2 lw 1.2, \
     'boxplot_F2_D10.dat' using (16):(yval(column(16))) lc rgb '#f28e00' dt 2 lw 1.2, \
     'boxplot_F2_D10.dat' using (17):(yval(column(17))) lc rgb '#7b2cbf' dt 2 lw 1.2
set terminal svg size 1000,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
