# Convergence orders: max |dh| against the reference as one discretization setting varies,
# with the least-squares slope (orders.csv, passed in as o_SCENE_SWEEP_METHOD) in the legend.
# Panels: gel cells (1D, tight tolerance), Fourier modes (2D), fixed step (every fixed-step
# method; in 1D against the same grid at the reference tolerance, column err_h_time, since
# the grid's own error hides the order in time). Called by gelview-bench with dir and fixed set (gnuplot -e).
slash(s, i) = i < 1 ? 0 : s[i:i] eq "/" ? i : slash(s, i - 1)
load (slash(ARG0, strlen(ARG0)) > 0 ? ARG0[1:slash(ARG0, strlen(ARG0))] : "")."methods.gp"
set terminal pngcairo size 1400,480 font "DejaVu Sans,10" enhanced
set output dir."/convergence.png"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set grid lc rgb "#dddddd"
set ylabel "max |h − h_{ref}| over the run (H)"
set tmargin at screen 0.90; set bmargin at screen 0.13
sel(s, m, w) = strcol(1) eq s && strcol(2) eq m && strcol(3) eq w && strcol(19) eq "ok"
order(s, w, m) = exists("o_".s."_".w."_".m) ? sprintf(", order %.2f", value("o_".s."_".w."_".m)) : ""

set multiplot
set key inside right top Left reverse box opaque samplen 2 font ",9"
set lmargin at screen 0.05; set rmargin at screen 0.27
set title "gel cells (1D, esdirk32 at a tight tolerance)"
set xlabel "gel cells (supernatant cells alike)"
set format x "%g"
# x: the data's own range, a little wider (not the next decades)
set autoscale xfix
set offsets graph 0.08, graph 0.08, 0, 0
set xtics 1, 2      # 1, 2, 4, 8, ...: a few tics in less than a decade
plot for [s in "strong_acid_1d weak_acid_1d"] dir."/".s.".csv" \
     using (sel(s, "esdirk32", "cells") ? $6 : NaN):17 with linespoints lc rgb word("#000000 #1f77b4", s eq "strong_acid_1d" ? 1 : 2) pt 7 \
     title s.order(s, "cells", "esdirk32") noenhanced

set lmargin at screen 0.33; set rmargin at screen 0.55
set title "Fourier modes (2D, esdirk32, 36 gel cells)"
set xlabel "Fourier modes nx/2"
plot for [s in "strong_acid weak_acid"] dir."/".s.".csv" \
     using (sel(s, "esdirk32", "modes") ? $8 / 2 : NaN):17 with linespoints lc rgb word("#000000 #1f77b4", s eq "strong_acid" ? 1 : 2) pt 7 \
     title s.order(s, "modes", "esdirk32") noenhanced

# the fixed-step methods each scene's CSV has (whichever this gelview-bench was built with);
# one colour and point per method, the 1D lines solid, the 2D ones dashed
do for [d in "1 2"] {
    f = dir."/".(d eq "1" ? "strong_acid_1d" : "strong_acid").".csv"
    l = ""
    do for [m in METHODS." ".fixed] {
        stats f using (strcol(2) eq m && strcol(3) eq "dt" ? 1 : 0) nooutput
        if (STATS_sum > 0 && strstrt(" ".l." ", " ".m." ") == 0) { l = l.(l eq "" ? "" : " ").m }
        stats f using (strcol(2) eq m && strcol(3) eq "dt" && strcol(19) eq "ok" ? 1 : 0) nooutput
        eval sprintf("ok%s_%s = %d", d, m, STATS_sum)
    }
    eval sprintf("fixed%s = '%s'", d, l)
}
nf(d, m) = value("ok".d."_".m) > 0 ? "" : " (no run finished)"
set lmargin at screen 0.61; set rmargin at screen 0.78
set title "fixed step (strong acid; 1D: time error only)"
set xlabel "time step Δt (τ)"
set format x "10^{%L}"
set autoscale x
set offsets 0, 0, 0, 0
set xtics autofreq
set key outside right top Left reverse box noopaque samplen 3 font ",9" title "solid: 1D, dashed: 2D"
plot for [m in fixed1] dir."/strong_acid_1d.csv" \
     using (sel("strong_acid_1d", m, "dt") ? $5 : NaN):20 with linespoints lc rgb mc(m) pt mp(m) \
     title "1D ".m.order("strong_acid_1d", "dt", m).nf(1, m) noenhanced, \
     for [m in fixed2] dir."/strong_acid.csv" \
     using (sel("strong_acid", m, "dt") ? $5 : NaN):17 with linespoints lc rgb mc(m) pt mp(m) ps 1.2 dashtype 2 \
     title "2D ".m.order("strong_acid", "dt", m).nf(2, m) noenhanced
unset multiplot
