# Work-precision diagrams: max |dh| against the median CPU time, one line per method (its
# tolerance or fixed-step sweep on the preset's grid; in 1D also the grid sweep at a tight
# tolerance), for strong_acid_1d, weak_acid_1d and strong_acid.
# Called by gelview-bench with dir, methods1 and methods2 set (gnuplot -e).
slash(s, i) = i < 1 ? 0 : s[i:i] eq "/" ? i : slash(s, i - 1)
load (slash(ARG0, strlen(ARG0)) > 0 ? ARG0[1:slash(ARG0, strlen(ARG0))] : "")."methods.gp"
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set terminal pngcairo size 960,520 font "DejaVu Sans,10" enhanced
set xlabel "median CPU time of one run (s; single thread: the wall time on an idle machine)"
set ylabel "max |h − h_{ref}| over the run (H)"
set grid lc rgb "#dddddd"
set key outside right top Left reverse box samplen 2 spacing 1.1 font ",9"
ok(m) = strcol(2) eq m && (strcol(3) eq "tol" || strcol(3) eq "dt") && strcol(19) eq "ok"
grid(m) = strcol(2) eq m && strcol(3) eq "cells" && strcol(19) eq "ok"
modes(m) = strcol(2) eq m && strcol(3) eq "modes" && strcol(19) eq "ok"

# The authors' FEniCS 1D code on this kind of machine, against a converged run, t <= 12
# (seconds, max |dh|, setting; comma-separated like the CSVs).
$FENICS << EOD
373,6.7e-5,1200 el. dt 1e-3
766,4.4e-5,3000 el. dt 1e-3
1658,5.4e-5,1200 el. dt 2e-4
EOD

do for [s in "strong_acid_1d weak_acid_1d strong_acid"] {
    set output dir."/wp_".s.".png"
    f = dir."/".s.".csv"
    FILE = f; EXTRA = strstrt(s, "_1d") > 0 ? methods1 : methods2
    eval in_csv
    ms = IN_CSV
    # a method with no run that finished is named so in the key (its line would be empty)
    do for [m in ms] {
        stats f using (ok(m) ? 1 : 0) nooutput
        eval sprintf("n_%s = %d", m, STATS_sum)
    }
    t(m) = value("n_".m) > 0 ? m : m." (no run finished)"
    set title "work-precision: ".s." (preset grid unless marked; error against the converged reference)" noenhanced
    unset arrow
    unset label
    set xrange [*:*]
    set yrange [*:*]
    # the data's own range, a little wider, so that no point sits on the border
    set autoscale xfix
    set autoscale yfix
    set offsets graph 0.04, graph 0.04, graph 0.05, graph 0.05
    if (s eq "strong_acid_1d") {
        set xrange [*:1e5]  # to the published setting (right)
        set arrow from 24000, graph 0 to 24000, graph 1 nohead dashtype 2 lc rgb "gray40"
        set label "FEniCS published setting\n(12000 el., dt 1e-4): ~6.7 h" at 24000, graph 0.85 right offset -0.5,0 font ",8" noenhanced
        set label "1200 el., dt 1e-3" at 373, 6.7e-5 right offset -0.8,0.6 font ",8" noenhanced
        set label "3000 el., dt 1e-3" at 766, 4.4e-5 center offset 0,-1.1 font ",8" noenhanced
        set label "1200 el., dt 2e-4" at 1658, 5.4e-5 left offset 0.8,0.6 font ",8" noenhanced
        # the finite-strain column (scene strong_acid_1d_finite) against its own reference
        ff = dir."/strong_acid_1d_finite.csv"
        fin = system("test -s '".ff."' && echo 1") eq "1"
        if (!fin) { ff = f }  # an older table: the lines below then draw nothing
        fok(m) = fin && ok(m)
        fgrid(m) = fin && grid(m)
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints lc rgb mc(m) pt mp(m) ps 0.9 title t(m) noenhanced, \
             f using (grid("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, 16-128 gel cells", \
             $FENICS using 1:2 with points pt 5 ps 1.2 lc rgb "black" title "FEniCS 1D (authors)", \
             ff using (fok("esdirk32") ? $21 : NaN):17 with linespoints lc rgb "#1f77b4" pt 6 ps 1.1 lw 2 dashtype 3 title (fin ? "esdirk32, finite strain" : ""), \
             ff using (fgrid("esdirk32") ? $21 : NaN):17 with linespoints pt 12 dashtype 3 lc rgb "gray50" title (fin ? "finite strain, 16-128 gel cells" : "")
    } else { if (s eq "weak_acid_1d") {
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints lc rgb mc(m) pt mp(m) ps 0.9 title t(m) noenhanced, \
             f using (grid("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, 16-128 gel cells"
    } else {
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints lc rgb mc(m) pt mp(m) ps 0.9 title t(m) noenhanced, \
             f using (modes("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, nx 16-176"
    } }
}
