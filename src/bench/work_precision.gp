# Work-precision diagrams: max |dh| against the median wall time, one line per method (its
# tolerance or fixed-step sweep on the preset's grid; in 1D also the grid sweep at a tight
# tolerance), for strong_acid_1d, weak_acid_1d and strong_acid.
# Called by gelview-bench with dir, methods1 and methods2 set (gnuplot -e).
set datafile separator ","
set logscale xy
set format x "10^{%L}"
set format y "10^{%L}"
set terminal pngcairo size 800,500 font "DejaVu Sans,10" enhanced
set xlabel "median CPU time of one run [s] (single thread: the wall time on an idle machine)"
set ylabel "max |h - h_{ref}| over the run"
set grid
set key inside right bottom box opaque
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
    ms = strstrt(s, "_1d") > 0 ? methods1 : methods2
    set title "work-precision: ".s." (preset grid unless marked; error against the converged reference)" noenhanced
    unset arrow
    unset label
    set xrange [*:*]
    set yrange [*:*]
    set key inside right bottom box opaque
    if (s eq "strong_acid_1d") {
        set key at 1.5e4, 5 right top box opaque  # above FEniCS, right of the curves
        set yrange [*:10]
        set xrange [*:1e5]
        set arrow from 24000, graph 0 to 24000, graph 1 nohead dashtype 2 lc rgb "gray40"
        set label "FEniCS published setting\n(12000 el., dt 1e-4): ~6.7 h" at 24000, graph 0.40 right offset -0.5,0 font ",8" noenhanced
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints pt 7 ps 0.8 title m noenhanced, \
             f using (grid("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, 16-128 gel cells", \
             $FENICS using 1:2 with points pt 5 ps 1.2 lc rgb "black" title "FEniCS 1D (authors)", \
             $FENICS using 1:2:(strcol(3)) with labels left offset 0.8,0 font ",8" notitle noenhanced
    } else { if (s eq "weak_acid_1d") {
        set key inside right bottom box opaque maxrows 5  # two columns below the curves
        set yrange [1e-9:*]
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints pt 7 ps 0.8 title m noenhanced, \
             f using (grid("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, 16-128 gel cells"
    } else {
        set key inside right top box opaque
        plot for [m in ms] f using (ok(m) ? $21 : NaN):17 with linespoints pt 7 ps 0.8 title m noenhanced, \
             f using (modes("esdirk32") ? $21 : NaN):17 with linespoints pt 4 dashtype 2 lc rgb "gray30" title "esdirk32, nx 16-176"
    } }
}
