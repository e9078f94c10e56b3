# mhbench figure: box plots of the final errors, F11, D = 10
# Regenerate from this directory: gnuplot boxplot_F11_D10.gp   (writes boxplot_F11_D10.png and boxplot_F11_D10.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'boxplot_F11_D10'
floor = 1e-08  # errors below this are drawn at it (log axis); missing values stay missing
clip(y) = (y != y ? NaN : (y > floor ? y : floor))
set datafile missing '?'
set logscale y
set format y '10^{%L}'
set grid
set title 'F11 (D = 10): final errors of the runs' noenhanced
set ylabel 'Final error'
set style data boxplot
set style boxplot outliers pointtype 7
set pointsize 0.6
set style fill solid 0.3 border -1
set boxwidth 0.6
set xrange [0.4:17.600000000000001]
set xtics ('SiMIDCS' 1, 'DCS' 2, 'DCS-reference' 3, 'LSHADE_cnEpSin' 4, 'LSHADE_SPACMA' 5, 'AROA' 6, 'EO' 7, 'AHA' 8, 'EEFO' 9, 'GKSO' 10, 'MSA' 11, 'LSHADE' 12, 'LSHADE_cnEpSin-cec2017-schedule' 13, 'LSHADE_cnEpSin-cec2017-code' 14, 'LSHADE_SPACMA-cec2017-schedule' 15, 'GKSO-100-iterations-cut' 16, 'GKSO-100-iterations' 17) rotate by -30 noenhanced
unset key
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,650 font ',11'
} else {
    set terminal png size 1000,650
}
set output outbase.'.png'
plot for [i=1:17] 'boxplot_F11_D10.dat' using (i):(clip(column(i))) lc i
set terminal svg size 1000,650 dynamic font ',11'
set output outbase.'.svg'
replot
set output
