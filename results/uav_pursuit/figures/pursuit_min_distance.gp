# mhbench UAV figure: pursuit: minimum pairwise distance of the pursuers still flying
# Regenerate from this directory: gnuplot pursuit_min_distance.gp   (writes pursuit_min_distance.png and pursuit_min_distance.svg)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'pursuit_min_distance'
set datafile missing '?'
set title 'pursuit: minimum pairwise distance of the pursuers still flying' noenhanced
set xlabel 't (PSCM step)'
set ylabel 'minimum pairwise distance (m)'
set grid
set yrange [0:*]
set key outside right top vertical
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1000,600 font ',11'
} else {
    set terminal png size 1000,600
}
set output outbase.'.png'
plot 'pursuit_min_distance.dat' index 0 using 1:2 with linespoints lw 1.5 pt 1 ps 0.5 title 'SiMIDCS' noenhanced, \
     'pursuit_min_distance.dat' index 1 using 1:2 with linespoints lw 1.5 pt 2 ps 0.5 title 'AHA' noenhanced, \
     'pursuit_min_distance.dat' index 2 using 1:2 with linespoints lw 1.5 pt 3 ps 0.5 title 'AROA' noenhanced, \
     'pursuit_min_distance.dat' index 3 using 1:2 with linespoints lw 1.5 pt 4 ps 0.5 title 'DCS' noenhanced, \
     'pursuit_min_distance.dat' index 4 using 1:2 with linespoints lw 1.5 pt 5 ps 0.5 title 'EEFO' noenhanced, \
     'pursuit_min_distance.dat' index 5 using 1:2 with linespoints lw 1.5 pt 6 ps 0.5 title 'EO' noenhanced, \
     'pursuit_min_distance.dat' index 6 using 1:2 with linespoints lw 1.5 pt 7 ps 0.5 title 'GKSO' noenhanced, \
     'pursuit_min_distance.dat' index 7 using 1:2 with linespoints lw 1.5 pt 8 ps 0.5 title 'MSA' noenhanced, \
     30 with lines lc rgb '#000000' dt 2 lw 1.5 title 'R + R = 30'
set terminal svg size 1000,600 dynamic font ',11'
set output outbase.'.svg'
replot
set output
