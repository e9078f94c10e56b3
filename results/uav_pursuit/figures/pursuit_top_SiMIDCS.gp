# mhbench UAV figure: pursuit, SiMIDCS: pursuers and evader (markers every 10 steps)
# Regenerate from this directory: gnuplot pursuit_top_SiMIDCS.gp   (writes pursuit_top_SiMIDCS.png and pursuit_top_SiMIDCS.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'pursuit_top_SiMIDCS'
set datafile missing '?'
set linetype 1 lc rgb '#d62728' lw 1.2
set linetype 2 lc rgb '#2ca02c' lw 1.2
set linetype 3 lc rgb '#d4a900' lw 1.2
set linetype 4 lc rgb '#8e44ad' lw 1.2
set linetype 5 lc rgb '#1f77b4' lw 1.2
set title 'pursuit, SiMIDCS: pursuers and evader (markers every 10 steps)' noenhanced
set size ratio -1
set xrange [1:513]
set yrange [1:513]
set xlabel 'x (m)'
set ylabel 'y (m)'
set grid
set key outside right top vertical
# circles: the 15 m collision volumes every 10 steps (pursuers in colour, evader black, labelled with t)
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,800 font ',11'
} else {
    set terminal png size 1000,800
}
set output outbase.'.png'
plot 'pursuit_top_SiMIDCS.dat' index 0 using 1:2:3 with lines lc variable lw 1.5 notitle, \
     'pursuit_top_SiMIDCS.dat' index 1 using 1:2:(15):3 with circles lc variable lw 1 notitle, \
     'pursuit_top_SiMIDCS.dat' index 2 using 1:2:3 with points pt 7 ps 1.4 lc variable notitle, \
     'pursuit_top_SiMIDCS.dat' index 3 using 1:2 with lines lc rgb '#000000' lw 1.5 title 'evader', \
     'pursuit_top_SiMIDCS.dat' index 4 using 1:2:(15) with circles lc rgb '#000000' lw 1 notitle, \
     'pursuit_top_SiMIDCS.dat' index 4 using 1:2:(sprintf('%d', $3)) with labels offset char 1.2,0.6 font ',9' notitle, \
     NaN with lines lt 1 lw 2.5 title 'pursuer 1' noenhanced, \
     NaN with lines lt 2 lw 2.5 title 'pursuer 2' noenhanced, \
     NaN with lines lt 3 lw 2.5 title 'pursuer 3' noenhanced, \
     NaN with lines lt 4 lw 2.5 title 'pursuer 4' noenhanced, \
     NaN with lines lt 5 lw 2.5 title 'pursuer 5' noenhanced
set terminal svg size 1000,800 dynamic font ',11'
set output outbase.'.svg'
replot
set output
