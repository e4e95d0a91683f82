# h(t) of the linear and the finite-strain column (make_finite.sh's CSVs):
# gnuplot -e "dir='DIR'" finite.gp
set terminal pngcairo size 1000,480 font "DejaVu Sans,9" enhanced
if (!exists("dir")) dir = "."
set datafile separator ","
set datafile columnheaders
csv(s) = dir . "/" . s . ".csv"
set key outside below center vertical Left reverse title " "
set xlabel "time t (τ)"
set grid lc rgb "#dddddd"
set style line 1 lw 2 lc rgb "#1f77b4"
set style line 2 lw 2 lc rgb "#d62728"
set style line 3 lw 2 dt 2 lc rgb "#2ca02c"
set xrange [0:6]
lin(g, c) = sprintf("linear, γ %s, χ %s", g, c)
fin(g, c) = sprintf("finite strain, γ %s, χ %s", g, c)

# The 1 M scene: the paper's gamma, chi in both models, and read through the finite law
set output dir . "/h_strong_acid_1d.png"
set multiplot layout 1,2 title "1 M acid, 1D column: linear against finite strain"
set title "gel height"
set ylabel "h (H)"
plot csv("strong_linear") u 1:2 w l ls 1 t lin("5.2389", "2.6194"), \
     csv("strong_finite") u 1:2 w l ls 2 t fin("5.2389", "2.6194"), \
     csv("strong_finite_read") u 1:2 w l ls 3 t fin("5.6996", "2.8498") . " (h(0) = 0.9057)"
set title "swelling from h(0)"
set ylabel "h − h(0) (H)"
plot csv("strong_linear") u 1:3 w l ls 1 t lin("5.2389", "2.6194"), \
     csv("strong_finite") u 1:3 w l ls 2 t fin("5.2389", "2.6194"), \
     csv("strong_finite_read") u 1:3 w l ls 3 t fin("5.6996", "2.8498")
unset multiplot

# The stronger burst: nu = 1300, gamma, chi read through the finite law, in both models
set output dir . "/h_strong_burst_1d.png"
set multiplot layout 1,2 title "stronger burst (ν = 1300 p̄): linear against finite strain"
set title "gel height"
set ylabel "h (H)"
plot csv("burst_linear") u 1:2 w l ls 1 t lin("5.6996", "2.8498"), \
     csv("burst_finite") u 1:2 w l ls 2 t fin("5.6996", "2.8498")
set title "swelling from h(0)"
set ylabel "h − h(0) (H)"
plot csv("burst_linear") u 1:3 w l ls 1 t lin("5.6996", "2.8498"), \
     csv("burst_finite") u 1:3 w l ls 2 t fin("5.6996", "2.8498")
unset multiplot
