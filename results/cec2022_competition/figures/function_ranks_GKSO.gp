# mhbench figure: GKSO's function ranks among the 30 entries of the CEC 2022 leaderboard
# Regenerate from this directory: gnuplot function_ranks_GKSO.gp   (writes function_ranks_GKSO.png and function_ranks_GKSO.svg)
reset
if (!exists("outbase")) outbase = 'function_ranks_GKSO'
set title 'GKSO: rank per function among 30 entries' noenhanced
set xrange [-0.5:1.5]
set yrange [12.5:0.5]
set xtics ('D = 10' 0, 'D = 20' 1)
set ytics 1
set format y 'F%g'
set cbrange [1:30]
set cblabel 'rank (1 = best)'
set palette defined (0 '#1a9850', 0.5 '#ffffbf', 1 '#d73027')
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 420,700 font ',11'
} else {
    set terminal png size 420,700
}
set output outbase.'.png'
plot 'function_ranks_GKSO.dat' using 1:2:3 with image notitle, \
     'function_ranks_GKSO.dat' using 1:2:(sprintf('%d', $3)) with labels font ',11' notitle
set terminal svg size 420,700 dynamic font ',11'
set output outbase.'.svg'
replot
set output
