# The regime maps from make_maps.sh's CSVs: gnuplot -e "dir='DIR'" maps.gp
# Log axes are drawn in log10 coordinates, so that the log-spaced grid is a regular image.
set terminal pngcairo size 1000,400 font "DejaVu Sans,9" enhanced
if (!exists("dir")) dir = "."
set datafile separator ","
set datafile missing ""
csv(s) = dir . "/" . s . ".csv"
set xlabel "acid strength φ_i (volume fraction; 1 M = 6e-3)" offset 0, -0.6
set bmargin 4.5
set format cb "%.0e"
set xtics ("6e-5\n0.01 M" log10(6e-5), "1.9e-4" log10(1.9e-4), "6e-4\n0.1 M" log10(6e-4), \
           "1.9e-3" log10(1.9e-3), "6e-3\n1 M" log10(6e-3))
set xrange [log10(6e-5) - 0.03 : log10(6e-3) + 0.03]
set palette cubehelix start 0.5 cycles -1.4 saturation 1.2
set style line 1 pt 7 ps 1.4 lc rgb "red"
set style textbox opaque
# A scene's point and name (dx: the name's offset in characters, left of the point if < 0).
scene(x, y, t, dx) = sprintf("set label '%s' at %g, %g %s point ls 1 offset %g, 1 front boxed", \
                             t, x, y, dx < 0 ? "right" : "left", dx)

# Map 1: peak swelling and its time over phi_i and the reaction rate r
set output dir . "/regime_phi_r.png"
set multiplot layout 1,2
set ylabel "reaction rate r (1/(τ · volume fraction))"
set ytics ("1250" log10(1250), "3950" log10(3952.8), "12500" log10(12500), \
           "39500" log10(39528), "125000" log10(125000))
set yrange [log10(1250) - 0.03 : log10(125000) + 0.03]
eval scene(log10(6e-3), log10(12500), "Fig. 2a", -0.8)
eval scene(log10(6e-5), log10(12500), "Fig. 2c (first step)", 0.8)
set title "peak swelling h_{peak} − h(0) (H), 1D column, t ≤ 12 τ"
set logscale cb
set cbrange [1e-3:0.2]
plot csv("regime_phi_r") u (log10($1)):(log10($2)):(column("swelling")) w image notitle
unset logscale cb
set format cb "%g"
set cbrange [0:3]
set title "time of the peak t_{peak} (τ)"
plot csv("regime_phi_r") u (log10($1)):(log10($2)):(column("t_peak")) w image notitle
unset multiplot
unset label
set format cb "%.0e"

# Map 2: peak swelling over phi_i and the diffusio-phoretic mobility nu
set output dir . "/regime_phi_nu.png"
set multiplot layout 1,2
set ylabel "diffusio-phoretic mobility ν (p̄)"
set ytics auto
set yrange [-7.5 : 457.5]
eval scene(log10(6e-3), 225, "Fig. 2a", -0.8)
eval scene(log10(6e-5), 225, "Fig. 2c (first step)", 0.8)
set title "peak swelling h_{peak} − h(0) (H)"
set logscale cb
set cbrange [1e-6:0.2]
plot csv("regime_phi_nu") u (log10($1)):2:(column("swelling")) w image notitle
unset logscale cb
set format cb "%g"
set cbrange [0:12]
set title "time of the peak t_{peak} (τ; 12 = no burst before the end)"
plot csv("regime_phi_nu") u (log10($1)):2:(column("t_peak")) w image notitle
unset multiplot
