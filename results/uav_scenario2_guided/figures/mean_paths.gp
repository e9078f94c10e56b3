# mhbench UAV figure: scenario2: mean path of each mission, by algorithm
# Regenerate from this directory: gnuplot mean_paths.gp   (writes mean_paths.png and mean_paths.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'mean_paths'
set datafile missing '?'
set linetype 101 lc rgb '#1f77b4' lw 3.4 dt 1
set linetype 102 lc rgb '#d62728' lw 3.05714 dt 1
set linetype 103 lc rgb '#2ca02c' lw 2.71429 dt 1
set linetype 104 lc rgb '#ff7f0e' lw 2.37143 dt 1
set linetype 105 lc rgb '#9467bd' lw 2.02857 dt 1
set linetype 106 lc rgb '#8c564b' lw 1.68571 dt 1
set linetype 107 lc rgb '#e377c2' lw 1.34286 dt 1
set linetype 108 lc rgb '#17becf' lw 1 dt 1
set title 'scenario2: mean path of each mission, by algorithm'."\n".'(squares: starts, labelled with the mission; circles: targets, r = 10)' noenhanced
set size ratio -1
set xrange [0:1000]
set yrange [0:1000]
set xlabel 'x (m)'
set ylabel 'y (m)'
set palette defined (0 '#f4f4f4', 1 '#c8c8c8', 2 '#8c8c8c')
set cblabel 'terrain height (m)'
set key outside center bottom horizontal maxrows 2 samplen 3 width 1
set tics out
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 900,900 font ',11'
} else {
    set terminal png size 900,900
}
set output outbase.'.png'
plot 'terrain.dat' matrix using (($1 + 0.5) * 5):(($2 + 0.5) * 5):3 with image notitle, \
     'mean_paths.dat' index 0 using 1:2 with lines lt 101 title 'SiMIDCS' noenhanced, \
     'mean_paths.dat' index 1 using 1:2 with lines lt 102 title 'AHA' noenhanced, \
     'mean_paths.dat' index 2 using 1:2 with lines lt 103 title 'AROA' noenhanced, \
     'mean_paths.dat' index 3 using 1:2 with lines lt 104 title 'DCS' noenhanced, \
     'mean_paths.dat' index 4 using 1:2 with lines lt 105 title 'EEFO' noenhanced, \
     'mean_paths.dat' index 5 using 1:2 with lines lt 106 title 'EO' noenhanced, \
     'mean_paths.dat' index 6 using 1:2 with lines lt 107 title 'GKSO' noenhanced, \
     'mean_paths.dat' index 7 using 1:2 with lines lt 108 title 'MSA' noenhanced, \
     'mean_paths.dat' index 8 using 1:2 with points pt 5 ps 1.4 lc rgb '#000000' notitle, \
     'mean_paths.dat' index 8 using 3:4:(10) with circles lc rgb '#000000' lw 1.5 notitle, \
     'mean_paths.dat' index 8 using 6:7:(sprintf('%d', $5)) with labels font ',13' tc rgb '#000000' notitle
set terminal svg size 900,900 dynamic font ',11'
set output outbase.'.svg'
replot
set output
