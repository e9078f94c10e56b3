# mhbench UAV figure: scenario1 AROA: all 120 test UAVs
# Regenerate from this directory: gnuplot top_AROA.gp   (writes top_AROA.png and top_AROA.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'top_AROA'
set datafile missing '?'
set linetype 1 lc rgb '#d62728' lw 1.2 pt 7
set linetype 2 lc rgb '#2ca02c' lw 1.2 pt 7
set linetype 3 lc rgb '#d4a900' lw 1.2 pt 7
set linetype 4 lc rgb '#8e44ad' lw 1.2 pt 7
set title 'scenario1 AROA: all 120 test UAVs' noenhanced
set size ratio -1
set xrange [1:513]
set yrange [1:513]
set xlabel 'x (m)'
set ylabel 'y (m)'
set palette defined (0 '#f4f4f4', 1 '#c8c8c8', 2 '#8c8c8c')
set cblabel 'terrain height (m)'
set key outside center bottom horizontal maxrows 2 samplen 2
set tics out
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 900,900 font ',11'
} else {
    set terminal png size 900,900
}
set output outbase.'.png'
plot 'terrain.dat' matrix using (($1 + 0.5) * 4):(($2 + 0.5) * 4):3 with image notitle, \
     'top_AROA.dat' index 1 using 1:2 with lines lc rgb '#000000' lw 3 dt 1 title 'guidance routes', \
     'top_AROA.dat' index 0 using 1:2:3 with lines lc variable lw 0.8 notitle, \
     'top_AROA.dat' index 2 using 1:2:3 with circles lc rgb '#1f3a93' fs transparent solid 0.35 border lc rgb '#1f3a93' title 'obstacles', \
     'top_AROA.dat' index 3 using 1:2:5 with points pt 5 ps 1.3 lc variable notitle, \
     'top_AROA.dat' index 3 using 3:4:(10) with circles lc rgb '#000000' lw 1.5 title 'start (square), target r = 10', \
     NaN with lines lt 1 lw 2.5 title 'mission 1', \
     NaN with lines lt 2 lw 2.5 title 'mission 2', \
     NaN with lines lt 3 lw 2.5 title 'mission 3', \
     NaN with lines lt 4 lw 2.5 title 'mission 4'
set terminal svg size 900,900 dynamic font ',11'
set output outbase.'.svg'
replot
set output
