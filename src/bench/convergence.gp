# Convergence orders: max |dh| against the reference as one discretization setting varies,
# with the least-squares slope (orders.csv, passed in as o_SCENE_SWEEP_METHOD) in the legend.
# Panels: gel cells (1D, tight tolerance), Fourier modes (2D), fixed step (every fixed-step
# method; in 1D against the same grid at the reference tolerance, column err_h_time, since
# the grid's own error hides the order in time). Called by gelview-bench with dir and fixed set (gnuplot -e).
set terminal pngcairo size 1200,450 font "DejaVu Sans,10" enhanced
set output dir."/convergence.png"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid
set key bottom left box opaque font ",9"
set ylabel "max |h - h_{ref}| over the run"
sel(s, m, w) = strcol(1) eq s && strcol(2) eq m && strcol(3) eq w && strcol(19) eq "ok"
order(s, w, m) = exists("o_".s."_".w."_".m) ? sprintf(", order %.2f", value("o_".s."_".w."_".m)) : ""

set multiplot layout 1,3
set title "gel cells (1D, esdirk32 at a tight tolerance)"
set xlabel "gel cells (supernatant cells alike)"
set format x "%g"
plot for [s in "strong_acid_1d weak_acid_1d"] dir."/".s.".csv" \
     using (sel(s, "esdirk32", "cells") ? $6 : NaN):17 with linespoints pt 7 \
     title s.order(s, "cells", "esdirk32") noenhanced

set title "Fourier modes (2D, esdirk32, 36 gel cells)"
set xlabel "modes nx/2"
plot for [s in "strong_acid weak_acid"] dir."/".s.".csv" \
     using (sel(s, "esdirk32", "modes") ? $8 / 2 : NaN):17 with linespoints pt 7 \
     title s.order(s, "modes", "esdirk32") noenhanced

set title "fixed step (strong acid; 1D: time error only)"
set xlabel "dt [tau]"
set format x "10^{%L}"
plot for [m in fixed] dir."/strong_acid_1d.csv" \
     using (sel("strong_acid_1d", m, "dt") ? $5 : NaN):20 with linespoints pt 7 \
     title "1D ".m.order("strong_acid_1d", "dt", m) noenhanced, \
     for [m in fixed] dir."/strong_acid.csv" \
     using (sel("strong_acid", m, "dt") ? $5 : NaN):17 with linespoints pt 5 dashtype 2 \
     title "2D ".m.order("strong_acid", "dt", m) noenhanced
unset multiplot
