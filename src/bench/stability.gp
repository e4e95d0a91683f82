# Stability map: per scene and fixed-step method (one row each), the largest stable step the
# probes found and the first failing one, beside the predicted explicit limits dz^2/(2 xi_a)
# and 1/(r phi*); how the first failing step failed is named on the right. Called by
# gelview-bench with dir set (gnuplot -e).
set terminal pngcairo size 900,760 font "DejaVu Sans,10" enhanced
set output dir."/stability.png"
set datafile separator ","
set datafile columnheaders
f = dir."/stability.csv"
# the rows, and where the scene changes (a dashed line between the scenes' blocks)
prev = ""; cuts = ""
stats f using (s_ = strcol(1), cuts = cuts.($0 > 0 && s_ ne prev ? sprintf(" %d", $0) : ""), prev = s_, $0) nooutput
n = STATS_records
do for [c in cuts] { set arrow from graph 0, first c - 0.5 to graph 1, first c - 0.5 nohead lc rgb "gray60" dt 2 }
set yrange [n - 0.5:-0.5]
set y2range [n - 0.5:-0.5]
set lmargin 30; set rmargin 12
set title "largest fixed step that runs clean (probes double Δt until a run fails)\nright: how the first failing step failed"
set logscale x
set format x "10^{%L}"
set xlabel "fixed time step Δt (τ)"
set autoscale xfix  # the data's range, a little wider
set offsets graph 0.04, graph 0.04, 0, 0
set grid xtics lc rgb "#dddddd"
set key outside bottom center horizontal maxrows 1 font ",9" samplen 1 width 1
set bmargin 5.5
set ytics scale 0 font ",9" noenhanced
set y2tics scale 0 font ",9" textcolor rgb "red" noenhanced
fail(w) = w eq "none" ? "none found" : w
plot f using ($7 > 0 ? $7 : NaN):0:ytic(strcol(1)." ".strcol(2)) with points pt 9 ps 1.6 lc rgb "forest-green" title "largest stable Δt", \
     f using ($8 > 0 ? $8 : NaN):0 with points pt 6 ps 1.6 lw 1.5 lc rgb "red" title "first failing Δt", \
     f using 11:0 with points pt 2 ps 1.3 lc rgb "blue" title "dz^2/(2 ξ_a)", \
     f using 12:0 with points pt 1 ps 1.3 lc rgb "purple" title "1/(r φ*)", \
     f using (NaN):0:y2tic(fail(strcol(9))) axes x1y2 notitle
