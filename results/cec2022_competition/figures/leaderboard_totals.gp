# mhbench figure: CEC 2022 leaderboard, final scores (submitted entries grey, ours coloured)
# Regenerate from this directory: gnuplot leaderboard_totals.gp   (writes leaderboard_totals.png and leaderboard_totals.svg)
reset
if (!exists("outbase")) outbase = 'leaderboard_totals'
set title 'CEC 2022 leaderboard (correct scoring): T_10 + T_20; grey = submitted, colour = ours' noenhanced
set style fill solid 0.9 border rgb '#404040'
set boxwidth 0.8
set xtics rotate by -45 left noenhanced font ',9'
set ylabel 'score'
set yrange [0:*]
set grid ytics
set bmargin 9
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1100,600 font ',11'
} else {
    set terminal png size 1100,600
}
set output outbase.'.png'
plot 'leaderboard_totals.dat' using 1:2:3:xtic(4) with boxes lc rgb variable notitle, \
     '' using 1:2:(sprintf('%.0f', $2)) with labels rotate by 90 left offset 0,0.5 font ',8' notitle
set terminal svg size 1100,600 dynamic font ',11'
set output outbase.'.svg'
replot
set output
