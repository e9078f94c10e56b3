# mhbench UAV figure: scenario1 SiMIDCS: 3-D view, first UAV of each mission
# Regenerate from this directory: gnuplot view3d.gp   (writes view3d.png)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'view3d'
set datafile missing '?'
set linetype 1 lc rgb '#d62728' lw 1.2 pt 7
set linetype 2 lc rgb '#2ca02c' lw 1.2 pt 7
set linetype 3 lc rgb '#d4a900' lw 1.2 pt 7
set linetype 4 lc rgb '#8e44ad' lw 1.2 pt 7
set title 'scenario1 SiMIDCS: 3-D view, first UAV of each mission' noenhanced
set xrange [1:513]
set yrange [1:513]
set zrange [0:160]
set view 55, 35
set view equal xy
set xyplane at 0
set xlabel 'x (m)'
set ylabel 'y (m)'
set zlabel 'z (m)' rotate parallel
set palette defined (0 '#4d7f3a', 1 '#b5a36a', 2 '#8a6a4a', 3 '#f0f0f0')
set cblabel 'terrain height (m)'
set pm3d corners2color max
set key outside right top vertical
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1100,850 font ',11'
} else {
    set terminal png size 1100,850
}
set output outbase.'.png'
splot 'terrain.dat' matrix every 2:2 using (($1 + 0.5) * 4):(($2 + 0.5) * 4):3 with pm3d notitle, \
      'view3d.dat' index 0 using 1:2:3:4 with lines lc variable lw 2.5 notitle, \
      'view3d.dat' index 1 using 1:2:3 with lines lc rgb '#1f3a93' lw 0.8 title 'obstacles', \
      NaN with lines lt 1 lw 2.5 title 'mission 1', \
      NaN with lines lt 2 lw 2.5 title 'mission 2', \
      NaN with lines lt 3 lw 2.5 title 'mission 3', \
      NaN with lines lt 4 lw 2.5 title 'mission 4'
set terminal svg size 1100,850 dynamic font ',11'
set output outbase.'.svg'
replot
set output
