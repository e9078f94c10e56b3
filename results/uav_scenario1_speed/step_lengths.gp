# Step-length distributions of Scenario 1 (all 8 algorithms, 960 flights each),
# by flight phase, for the paper profile, the released_code profile and the
# paper profile with guidance. Data: step_lengths_phase_hist.dat (step_lengths.py).
set terminal pngcairo size 1200,420 font ',10'
set output 'step_lengths.png'
set multiplot layout 1,3
set style data histeps
set xlabel 'step length l (m)'
set ylabel 'share of all steps'
set xrange [2:10.25]
set logscale y
set yrange [1e-4:1]
set key top left
set format y '10^{%L}'
titles = "paper released_code guided"
do for [r=0:2] {
  set title sprintf("Scenario 1, %s", word(titles, r+1)) noenhanced
  plot 'step_lengths_phase_hist.dat' index 3*r+0 using 1:3 lw 2 lc rgb '#d62728' title 'climb (dz > 0.5)', \
       '' index 3*r+1 using 1:3 lw 2 lc rgb '#1f77b4' title 'level', \
       '' index 3*r+2 using 1:3 lw 2 lc rgb '#2ca02c' title 'descent (dz < -0.5)'
}
unset multiplot
