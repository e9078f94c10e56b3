# mhbench UAV figure: scenario1 AROA: altitude and terrain along the first UAV of each mission
# Regenerate from this directory: gnuplot terrain_profile_AROA.gp   (writes terrain_profile_AROA.png)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'terrain_profile_AROA'
set datafile missing '?'
set linetype 1 lc rgb '#d62728' lw 1.2 pt 7
set linetype 2 lc rgb '#2ca02c' lw 1.2 pt 7
set linetype 3 lc rgb '#d4a900' lw 1.2 pt 7
set linetype 4 lc rgb '#8e44ad' lw 1.2 pt 7
set xlabel 's_k'
set ylabel 'height (m)'
set grid
set key below horizontal samplen 2
set yrange [0:*]
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1100,940 font ',11'
} else {
    set terminal png size 1100,940
}
set output outbase.'.png'
set multiplot layout 2,2 title 'scenario1 AROA: altitude and terrain along the first UAV of each mission' noenhanced
set title 'mission 1, UAV 1' noenhanced
plot 'terrain_profile_AROA.dat' index 1 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 1 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 0 using 1:2 with linespoints lt 1 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 2, UAV 2' noenhanced
plot 'terrain_profile_AROA.dat' index 3 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 3 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 2 using 1:2 with linespoints lt 2 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 3, UAV 3' noenhanced
plot 'terrain_profile_AROA.dat' index 5 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 5 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 4 using 1:2 with linespoints lt 3 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 4, UAV 4' noenhanced
plot 'terrain_profile_AROA.dat' index 7 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 7 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 6 using 1:2 with linespoints lt 4 ps 0.35 lw 1.5 title 'UAV z'
unset multiplot
set terminal svg size 1100,940 dynamic font ',11'
set output outbase.'.svg'
set multiplot layout 2,2 title 'scenario1 AROA: altitude and terrain along the first UAV of each mission' noenhanced
set title 'mission 1, UAV 1' noenhanced
plot 'terrain_profile_AROA.dat' index 1 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 1 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 0 using 1:2 with linespoints lt 1 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 2, UAV 2' noenhanced
plot 'terrain_profile_AROA.dat' index 3 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 3 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 2 using 1:2 with linespoints lt 2 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 3, UAV 3' noenhanced
plot 'terrain_profile_AROA.dat' index 5 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 5 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 4 using 1:2 with linespoints lt 3 ps 0.35 lw 1.5 title 'UAV z'
set title 'mission 4, UAV 4' noenhanced
plot 'terrain_profile_AROA.dat' index 7 using 1:2 with lines lc rgb '#000000' lw 1.2 title 'h(x,y) (planning DGM)', \
     'terrain_profile_AROA.dat' index 7 using 1:3 with lines lc rgb '#1f5fbf' lw 1.2 title 'h + H_{safe}', \
     'terrain_profile_AROA.dat' index 6 using 1:2 with linespoints lt 4 ps 0.35 lw 1.5 title 'UAV z'
unset multiplot
set output
