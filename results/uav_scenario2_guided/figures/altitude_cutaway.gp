# mhbench UAV figure: scenario2: altitude cut-away, z against s_k
# Regenerate from this directory: gnuplot altitude_cutaway.gp   (writes altitude_cutaway.png)
reset  # (several scripts may run in one gnuplot)
if (!exists("outbase")) outbase = 'altitude_cutaway'
set datafile missing '?'
set linetype 1 lc rgb '#d62728' lw 1.2 pt 7
set linetype 2 lc rgb '#2ca02c' lw 1.2 pt 7
set linetype 3 lc rgb '#d4a900' lw 1.2 pt 7
set linetype 4 lc rgb '#8e44ad' lw 1.2 pt 7
set xlabel 's_k'
set ylabel 'z (m)'
set grid
set yrange [15:55]
unset key
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
    set terminal pngcairo size 1680,800 font ',11'
} else {
    set terminal png size 1680,800
}
set output outbase.'.png'
set multiplot layout 2,4 title 'scenario2: altitude cut-away, z against s_k (mission 1 red, 2 green, 3 yellow, 4 purple; every test UAV)' noenhanced
set title 'SiMIDCS' noenhanced
plot 'altitude_cutaway.dat' index 0 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'AHA' noenhanced
plot 'altitude_cutaway.dat' index 1 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'AROA' noenhanced
plot 'altitude_cutaway.dat' index 2 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'DCS' noenhanced
plot 'altitude_cutaway.dat' index 3 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'EEFO' noenhanced
plot 'altitude_cutaway.dat' index 4 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'EO' noenhanced
plot 'altitude_cutaway.dat' index 5 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'GKSO' noenhanced
plot 'altitude_cutaway.dat' index 6 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'MSA' noenhanced
plot 'altitude_cutaway.dat' index 7 using 1:2:3 with lines lc variable lw 0.6 notitle
unset multiplot
set terminal svg size 1680,800 dynamic font ',11'
set output outbase.'.svg'
set multiplot layout 2,4 title 'scenario2: altitude cut-away, z against s_k (mission 1 red, 2 green, 3 yellow, 4 purple; every test UAV)' noenhanced
set title 'SiMIDCS' noenhanced
plot 'altitude_cutaway.dat' index 0 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'AHA' noenhanced
plot 'altitude_cutaway.dat' index 1 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'AROA' noenhanced
plot 'altitude_cutaway.dat' index 2 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'DCS' noenhanced
plot 'altitude_cutaway.dat' index 3 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'EEFO' noenhanced
plot 'altitude_cutaway.dat' index 4 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'EO' noenhanced
plot 'altitude_cutaway.dat' index 5 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'GKSO' noenhanced
plot 'altitude_cutaway.dat' index 6 using 1:2:3 with lines lc variable lw 0.6 notitle
set title 'MSA' noenhanced
plot 'altitude_cutaway.dat' index 7 using 1:2:3 with lines lc variable lw 0.6 notitle
unset multiplot
set output
