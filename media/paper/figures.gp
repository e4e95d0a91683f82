# The paper's figures from the tables in media/paper/data/ (tables.py writes them from a
# make_figures.sh run): gnuplot -e "data='DIR'; out='DIR'" figures.gp
if (!exists("data")) data = "data"
if (!exists("out")) out = "."
set terminal pngcairo size 900,330 font "DejaVu Sans,10" linewidth 1.2 enhanced
set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
csv(s) = data . "/" . s . ".csv"
load data . "/s1_fits.gp"   # tau_r1, tau_r2, their lines' centroids, h(0) (tables.py)
# two panels side by side, room below for a common key or the x labels
set tmargin at screen 0.90; set bmargin at screen 0.26
L1 = "set lmargin at screen 0.10; set rmargin at screen 0.48"
L2 = "set lmargin at screen 0.60; set rmargin at screen 0.98"
common_key = "set key at screen 0.5, screen 0.015 center bottom horizontal samplen 3 width 2 box"
set style line 1 lc rgb "black" lw 1.5
set style line 2 lc rgb "#1f77b4" lw 1.5 dt 2

# Fig. 2a, c: h(t), the column and the film's centre band
set output out . "/fig2_height.png"
set multiplot
set xlabel "t (τ)"; set ylabel "film height h (H)"
eval L1; eval common_key
set title "(a) 1 M acid"
plot [0:12] csv("s1") u "t":"h" w l ls 1 t "1D column", csv("s2") u "t":"h" w l ls 2 t "2D film, centre band"
eval L2; unset key
set title "(c) 0.01 M, then 0.05 M at t = 8.4 τ"
plot [0:24] csv("w1") u "t":"h" w l ls 1, csv("w2") u "t":"h" w l ls 2
unset multiplot

# Fig. 2b, d: the bound copper
set output out . "/fig2_bound.png"
set multiplot
set ylabel "bound copper ∫ b dz (H)"
eval L1; eval common_key
set title "(b) 1 M acid"
plot [0:3][0:*] csv("s1") u "t":"bound_cu" w l ls 1 t "1D column", csv("s2") u "t":"bound_cu" w l ls 2 t "2D film, centre band"
eval L2; unset key
set title "(d) 0.01 M, then 0.05 M at t = 8.4 τ"
plot [0:24][0:*] csv("w1") u "t":"bound_cu" w l ls 1, csv("w2") u "t":"bound_cu" w l ls 2
unset multiplot

# Figs. S2-S4: profiles across the column (1D) at six times, one block per time; the key
# right of each panel (the two panels' times differ)
set datafile separator whitespace
set datafile nocolumnheaders
prof(s) = sprintf("%s/%s_prof.dat", data, s)
array T1[6] = [0.1, 0.3, 0.5, 0.8, 1.5, 4.0]
array T2[6] = [8.5, 9.0, 10.0, 12.0, 16.0, 24.0]
# six colours that stay apart (tab10 without the red and green pair's neighbours)
COL = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b"
set tmargin at screen 0.90; set bmargin at screen 0.15
set terminal pngcairo size 960,330
L1 = "set lmargin at screen 0.09; set rmargin at screen 0.36; set key at screen 0.37, screen 0.90 left top Left reverse samplen 2 font ',9'"
L2 = "set lmargin at screen 0.60; set rmargin at screen 0.86; set key at screen 0.87, screen 0.90 left top Left reverse samplen 2 font ',9'"
set output out . "/s2_displacement.png"
set multiplot
set xlabel "z (H)"; set ylabel "displacement u_z (H)"
eval L1
set title "(a) 1 M"
plot [0:1] for [i=1:6] prof("s1") index i-1 u 1:2 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T1[i])
eval L2
set title "(b) 0.05 M (after t = 8.4 τ)"
plot [0:1] for [i=1:6] prof("w1") index i-1 u 1:2 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T2[i])
unset multiplot

set output out . "/s3_bound.png"
set multiplot
set ylabel "volume fraction"
eval L1
set title "(a) 1 M: b (solid), β (dashed)"
set label 2 "t = 1.5, 4 τ: b ≈ 0 (on the axis),\nβ = 0.036 (the two lines overlap)" at graph 0.03, graph 0.69 left font ",8" textcolor rgb "gray30"
plot [0:1][0:0.04] for [i=1:6] prof("s1") index i-1 u 1:3 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T1[i]), \
     for [i=1:6] prof("s1") index i-1 u 1:4 w l dt 2 lc rgb word(COL, i) notitle
eval L2
unset label 2
set title "(b) 0.05 M: b (solid), β (dashed)"
plot [0:1][0:0.04] for [i=1:6] prof("w1") index i-1 u 1:3 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T2[i]), \
     for [i=1:6] prof("w1") index i-1 u 1:4 w l dt 2 lc rgb word(COL, i) notitle
unset multiplot

set output out . "/s4_free.png"
set multiplot
set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 3 lc rgb "gray"
set label 1 "gel | supernatant" at 1, graph 0.96 left offset 0.5, 0 font ",8" textcolor rgb "gray40"
set xlabel "z (H; the gel below z = 1)"
eval L1
set title "(a) 1 M: free copper c (solid), acid a/10 (dashed)"
plot [0:30][0:*] for [i=1:6] prof("s1") index i-1 u 1:5 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T1[i]), \
     for [i=1:6] prof("s1") index i-1 u 1:($6/10) w l dt 2 lc rgb word(COL, i) notitle
eval L2
set title "(b) 0.05 M: c (solid), acid a (dashed)"
plot [0:30][0:*] for [i=1:6] prof("w1") index i-1 u 1:5 w l lw 1.5 lc rgb word(COL, i) t sprintf("t = %g τ", T2[i]), \
     for [i=1:6] prof("w1") index i-1 u 1:6 w l dt 2 lc rgb word(COL, i) notitle
unset multiplot
unset arrow 1; unset label 1

# Fig. S5: the chemical stress terms of Eq. 13 against du/dt, 1 M
set terminal pngcairo size 520,340 font "DejaVu Sans,10" enhanced
set output out . "/s5_eq13_terms.png"
set lmargin; set rmargin; set tmargin; set bmargin
set title "|γ ∂b/∂z + χ ∂β/∂z| / |∂u_z/∂t|, 1 M"
set xlabel "t (τ)"; set ylabel "z (H)"
set cblabel "log_{10} of the ratio"
set palette defined (0 "white", 0.4 "#9ecae1", 0.7 "#3182bd", 1 "#08306b")
set cbrange [-14:-4]
unset key; unset grid
plot [0:4][0:1] data . "/s1_eq13.dat" u 1:2:3 w image
set grid; unset cblabel

# the time-scale figure (Fig. S6): ln of the relative height change with the fitted slopes
set terminal pngcairo size 900,330 font "DejaVu Sans,10" linewidth 1.2 enhanced
set output out . "/s6_timescales.png"
set datafile separator ","
set datafile columnheaders
set multiplot
set tmargin at screen 0.90; set bmargin at screen 0.26
L1 = "set lmargin at screen 0.10; set rmargin at screen 0.48"
L2 = "set lmargin at screen 0.60; set rmargin at screen 0.98"
set xlabel "t (τ)"; set ylabel "ln((h − h(0)) / H)"
eval L1
set bmargin at screen 0.16
set key inside right top Left reverse samplen 2 box opaque font ",9"  # above the curve's tail, right of the tau_D slope
set title "(a) 1 M, fits over their windows"
plot [0:12][-10:-2] csv("s1") u "t":(column("h_r") > 0 ? log(column("h_r")) : NaN) w l ls 1 t "gelview (1D)", \
     [from1:to1] ym1 - (x - tm1) / tau1 w l lw 4 lc rgb "#d62728" t sprintf("τ_{r1} = %.3g τ", tau1), \
     [from2:to2] ym2 - (x - tm2) / tau2 w l lw 4 lc rgb "#1f77b4" t sprintf("τ_{r2} = %.3g τ", tau2), \
     [tpk:tpk+3] ypk - (x - tpk) * pi**2 / 4 w l dt 2 lc rgb "gray40" t "slope of τ_D = 4/π^2"
eval L2; unset key
set title "(b) 0.01 M, then 0.05 M at t = 8.4 τ"
plot [0:24] csv("w1") u "t":(column("h_r") > 0 ? log(column("h_r")) : NaN) w l ls 1
unset multiplot

# Fig. S8: the hysteresis loops -p_avg against h_r = h - h(0)
set output out . "/s8_hysteresis.png"
set multiplot
set bmargin at screen 0.16
unset key
set ylabel "−p_{avg} (p̄)"
set xlabel "h_r = h − h(0) (H)"
eval L1
set title "(a) 1 M, 1D column, t = 0–12 τ"
plot csv("s1") u "h_r":(-column("p_avg")) w l ls 1
eval L2
set title "(b) 0.01 M, then 0.05 M, t = 0–24 τ"
set logscale x; set format x "10^{%L}"; set xlabel "h_r = h − h(0) (H, log scale)"
plot [1e-6:*] csv("w1") u (column("h_r") > 0 ? column("h_r") : NaN):(-column("p_avg")) w l ls 1
unset logscale x
unset multiplot
