# The paper's figures from a make_figures.sh run: gnuplot -e "run='DIR'; out='DIR'" figures.gp
set terminal pngcairo size 720,300 font "DejaVu Sans,9" linewidth 1.2
set datafile separator ","
set key top right box opaque samplen 2
set grid lc rgb "#dddddd"
csv(s) = run . "/" . s . ".csv"
load run . "/s1_fits.gp"   # tau_r1, tau_r2, their lines' centroids, h(0) (tables.py)

# Fig. 2a, c: h(t), the column and the film's centre band
set output out . "/fig2_height.png"
set multiplot layout 1,2
set xlabel "t / tau"; set ylabel "h / H"
set title "(a) 1 M acid"
plot [0:12] csv("s1") u "t":"h" w l lc rgb "black" t "1D", csv("s2") u "t":"h" w l lc rgb "blue" t "2D centre band"
set title "(c) 0.01 M, then 0.05 M at t = 8.4"
plot [0:24] csv("w1") u "t":"h" w l lc rgb "black" t "1D", csv("w2") u "t":"h" w l lc rgb "blue" t "2D centre band"
unset multiplot

# Fig. 2b, d: the bound copper
set output out . "/fig2_bound.png"
set multiplot layout 1,2
set ylabel "bound copper: integral of b dz"
set title "(b) 1 M acid"
plot [0:3] csv("s1") u "t":"bound_cu" w l lc rgb "black" t "1D", csv("s2") u "t":"bound_cu" w l lc rgb "blue" t "2D centre band"
set title "(d) 0.01 M, then 0.05 M at t = 8.4"
plot [0:24] csv("w1") u "t":"bound_cu" w l lc rgb "black" t "1D", csv("w2") u "t":"bound_cu" w l lc rgb "blue" t "2D centre band"
unset multiplot

# Figs. S2-S4: profiles across the column (1D) at six times
set datafile separator whitespace
prof(s, t) = sprintf("%s/%s_prof_%g.dat", run, s, t)
array T1[6] = [0.1, 0.3, 0.5, 0.8, 1.5, 4.0]
array T2[6] = [8.5, 9.0, 10.0, 12.0, 16.0, 24.0]
set key bottom left
set output out . "/s2_displacement.png"
set multiplot layout 1,2
set xlabel "z / H"; set ylabel "u_z / H"
set title "(a) 1 M"
plot [0:1] for [i=1:6] prof("s1", T1[i]) u 1:2 w l lw 1.5 t sprintf("t = %g", T1[i])
set title "(b) 0.05 M (after t = 8.4)"
plot [0:1] for [i=1:6] prof("w1", T2[i]) u 1:2 w l lw 1.5 t sprintf("t = %g", T2[i])
unset multiplot

set output out . "/s3_bound.png"
set multiplot layout 1,2
set ylabel "volume fraction"; set key top right
set title "(a) 1 M: b (solid), beta (dashed)"
plot [0:1][0:0.04] for [i=1:6] prof("s1", T1[i]) u 1:3 w l lw 1.5 lc i t sprintf("t = %g", T1[i]), \
     for [i=1:6] prof("s1", T1[i]) u 1:4 w l dt 2 lc i notitle
set title "(b) 0.05 M: b (solid), beta (dashed)"
plot [0:1][0:0.04] for [i=1:6] prof("w1", T2[i]) u 1:3 w l lw 1.5 lc i t sprintf("t = %g", T2[i]), \
     for [i=1:6] prof("w1", T2[i]) u 1:4 w l dt 2 lc i notitle
unset multiplot

set output out . "/s4_free.png"
set multiplot layout 1,2
set arrow 1 from 1, graph 0 to 1, graph 1 nohead dt 3 lc rgb "gray"
set title "(a) 1 M: free copper c (solid), acid a / 10 (dashed)"
plot [0:30] for [i=1:6] prof("s1", T1[i]) u 1:5 w l lw 1.5 lc i t sprintf("t = %g", T1[i]), \
     for [i=1:6] prof("s1", T1[i]) u 1:($6/10) w l dt 2 lc i notitle
set title "(b) 0.05 M: c (solid), acid a (dashed)"
plot [0:30] for [i=1:6] prof("w1", T2[i]) u 1:5 w l lw 1.5 lc i t sprintf("t = %g", T2[i]), \
     for [i=1:6] prof("w1", T2[i]) u 1:6 w l dt 2 lc i notitle
unset multiplot
unset arrow 1

# Fig. S5: the chemical stress terms of Eq. 13 against du/dt, 1 M
set terminal pngcairo size 480,320 font "DejaVu Sans,9"
set output out . "/s5_eq13_terms.png"
set title "|gamma db/dz + chi dbeta/dz| / |du/dt|, 1 M (log10)"
set xlabel "t / tau"; set ylabel "z / H"
set palette defined (0 "white", 0.4 "#9ecae1", 0.7 "#3182bd", 1 "#08306b")
set cbrange [-14:-4]
unset key; unset grid
plot [0:4][0:1] run . "/s1_eq13.dat" u 1:2:3 w image
set grid; set key

# the time-scale figure (Fig. S6): ln of the relative height change with the fitted slopes
set terminal pngcairo size 720,300 font "DejaVu Sans,9"
set output out . "/s6_timescales.png"
set datafile separator ","
set multiplot layout 1,2
set xlabel "t / tau"; set ylabel "ln((h - h(0)) / H)"
set key top right
set title "(a) 1 M, fits over the windows"
plot [0:12][-10:-2] csv("s1") u "t":(log($2 - h0s)) w l lc rgb "black" t "gelview", \
     [from1:to1] ym1 - (x - tm1) / tau1 w l lw 3 lc rgb "red" t sprintf("tau_{r1} = %.3g", tau1), \
     [from2:to2] ym2 - (x - tm2) / tau2 w l lw 3 lc rgb "blue" t sprintf("tau_{r2} = %.3g", tau2), \
     [tpk:tpk+3] ypk - (x - tpk) * pi**2 / 4 w l dt 2 lc rgb "gray" t "tau_D = 4/pi^2"
set title "(b) 0.01 M, then 0.05 M"
plot [0:24] csv("w1") u "t":(($2 - h0w) > 0 ? log($2 - h0w) : NaN) w l lc rgb "black" t "gelview"
unset multiplot

# Fig. S8: the hysteresis loops -p_avg against h_r = h - h(0)
set output out . "/s8_hysteresis.png"
set multiplot layout 1,2
set ylabel "-p_{avg} / pbar"; set key bottom right
set title "(a) 1 M"
set xlabel "h_r / H"
plot csv("s1") u ($2 - h0s):(-$6) w l lc rgb "black" t "1D, t = 0..12"
set title "(b) 0.01 M, then 0.05 M"
set logscale x; set format x "10^{%L}"; set xlabel "h_r / H (log)"
plot [1e-6:*] csv("w1") u (($2 - h0w) > 0 ? $2 - h0w : NaN):(-$6) w l lc rgb "black" t "1D, t = 0..24"
unset logscale x
unset multiplot
