# Stability map: per scene and fixed-step method, the largest stable step the probes found
# and the first failing one (labelled with how it failed), beside the predicted explicit
# limits dz^2/(2 xi_a) and 1/(r phi*). Called by gelview-bench with dir set (gnuplot -e).
set terminal pngcairo size 800,500 font "DejaVu Sans,10" enhanced
set output dir."/stability.png"
set datafile separator ","
set datafile columnheaders
set logscale y
set format y "10^{%L}"
set ylabel "time step dt [tau]"
set grid ytics
set key outside bottom center horizontal font ",9"
set xtics rotate by -30 font ",8" noenhanced
set offsets 0.5, 0.5, graph 0.1, graph 0.05
set title "largest fixed step that runs clean (probes double dt until a run fails)"
f = dir."/stability.csv"
plot f using 0:($7 > 0 ? $7 : NaN):xticlabels(strcol(1)." ".strcol(2)) with points pt 9 ps 2 lc rgb "forest-green" title "largest stable dt", \
     f using 0:($8 > 0 ? $8 : NaN) with points pt 6 ps 2 lc rgb "red" title "first failing dt", \
     f using 0:($8 > 0 ? $8 : NaN):9 with labels offset 0,1.2 font ",8" textcolor rgb "red" notitle noenhanced, \
     f using 0:11 with points pt 2 ps 1.5 lc rgb "blue" title "dz^2/(2 xi_a)", \
     f using 0:12 with points pt 1 ps 1.5 lc rgb "purple" title "1/(r phi*)"
