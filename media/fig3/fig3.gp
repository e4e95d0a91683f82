# The charts of docs/fig3_timing.md from the sweeps' CSVs (media/fig3/make_fig3.sh).
# gnuplot -e "dir='media/fig3'" media/fig3/fig3.gp
if (!exists("dir")) dir = "."
set datafile separator ","
set datafile columnheaders
set terminal pngcairo size 900,720 font "DejaVu Sans,11" linewidth 1.5 enhanced
set grid lc rgb "#dddddd"
T_COL = 0.8192; H_COL = 0.98505; T_PAPER = 0.5
LW = 0.02 * sqrt(2 * pi)           # lambda sqrt(2 pi): the dip's acid per unit h2
diag(z0, h2) = abs(z0 - (1.04 + h2 * LW)) < 2e-6 ? h2 : NaN
set style line 1 lc rgb "#1f77b4" pt 6 ps 1.6 lw 2 dt 2 # reversal: open, dashed, drawn last
set style line 2 lc rgb "#d62728" pt 5 ps 1.0 lw 2      # break-up
set style line 3 lc rgb "#2ca02c" pt 9 ps 0.9 lw 2      # centre peak
set style line 4 lc rgb "#000000" dt 2 lw 1.5           # column
set style line 5 lc rgb "#ff7f0e" dt 3 lw 2             # paper 0.5

# ---- 1: the dip depth h2
set output dir."/fig3_dip.png"
set multiplot
set lmargin at screen 0.10; set rmargin at screen 0.70
set key outside right top Left reverse samplen 2 width -2 spacing 1.2 font ",10"
set tmargin at screen 0.96; set bmargin at screen 0.56
set ylabel "time (τ)"
set xrange [-0.001:0.033]; set yrange [0.25:0.95]
set format x ""
plot dir."/fig3_dip.csv" using "acid.dip_depth":"t_max_leaves_centre" with linespoints ls 2 title "break-up (max leaves centre)", \
     "" using "acid.dip_depth":"t_peak" with linespoints ls 3 title "centre-band peak time", \
     "" using "acid.dip_depth":"t_flow_reversal" with linespoints ls 1 title "flow reversal at L/2", \
     dir."/fig3_dip_amount.csv" using (diag(column("acid.z0"), column("acid.dip_depth"))):"t_max_leaves_centre" with points lc rgb "#d62728" pt 4 ps 2.2 lw 2 title "break-up, acid = column's", \
     "" using (diag(column("acid.z0"), column("acid.dip_depth"))):"t_peak" with points lc rgb "#2ca02c" pt 8 ps 2.2 lw 2 title "peak time, acid = column's", \
     "" using (diag(column("acid.z0"), column("acid.dip_depth"))):"t_flow_reversal" with points lc rgb "#1f77b4" pt 12 ps 2.2 lw 2 title "reversal, acid = column's", \
     T_COL with lines ls 4 title "column's peak time 0.82", \
     T_PAPER with lines ls 5 title "paper: reversal, break-up 0.5"
set tmargin at screen 0.52; set bmargin at screen 0.09
set format x "%g"
set xlabel "dip depth h_2 of the acid front (ζ; Table S1: 0.03158)"
set ylabel "centre-band peak h (H)"
set yrange [0.98:1.016]
plot dir."/fig3_dip.csv" using "acid.dip_depth":"h_peak" with linespoints ls 3 title "centre-band peak h", \
     dir."/fig3_dip_amount.csv" using (diag(column("acid.z0"), column("acid.dip_depth"))):"h_peak" with points lc rgb "#2ca02c" pt 8 ps 1.8 title "peak h, acid = column's", \
     H_COL with lines ls 4 title "column's peak h 0.985"
unset multiplot

# ---- 2: lambda, Gamma, Poisson ratio, zeta length: the three times
set output dir."/fig3_params.png"
set terminal pngcairo size 900,760 font "DejaVu Sans,11" linewidth 1.5
set multiplot
unset title
set key off
set yrange [0.1:1.0]
set ylabel "time (τ)"
set lmargin at screen 0.09; set rmargin at screen 0.47
set tmargin at screen 0.90; set bmargin at screen 0.56
set xlabel "dip width λ (L; Table S1: 0.02)"
set xrange [0:0.085]
plot dir."/fig3_width.csv" using "acid.dip_width":"t_max_leaves_centre" with linespoints ls 2, \
     "" using "acid.dip_width":"t_peak" with linespoints ls 3, \
     "" using "acid.dip_width":"t_flow_reversal" with linespoints ls 1, T_COL with lines ls 4, T_PAPER with lines ls 5
set lmargin at screen 0.58; set rmargin at screen 0.97
set logscale x
set xrange [100:40000]
set format x "10^{%L}"
set xlabel "front steepness Γ^{(2D)} (1/ζ; Table S1: 8000)"
plot dir."/fig3_gamma.csv" using "acid.Gamma":"t_max_leaves_centre" with linespoints ls 2, \
     "" using "acid.Gamma":"t_peak" with linespoints ls 3, \
     "" using "acid.Gamma":"t_flow_reversal" with linespoints ls 1, T_COL with lines ls 4, T_PAPER with lines ls 5
unset logscale x
set format x "%g"
set lmargin at screen 0.09; set rmargin at screen 0.47
set tmargin at screen 0.44; set bmargin at screen 0.10
set xlabel "Poisson ratio of the gel (gelview: 0.25)"
set xrange [-0.02:0.51]
plot dir."/fig3_poisson.csv" using "model.poisson":"t_max_leaves_centre" with linespoints ls 2, \
     "" using "model.poisson":"t_peak" with linespoints ls 3, \
     "" using "model.poisson":"t_flow_reversal" with linespoints ls 1, T_COL with lines ls 4, T_PAPER with lines ls 5
set lmargin at screen 0.58; set rmargin at screen 0.97
set xlabel "length of one unit of ζ (H; gelview: α = 770)"
set xrange [-100:2600]
zl(z) = z == 0 ? 770 : z
pj(i, v) = column("model.interface_pressure") == i ? v : NaN
plot dir."/fig3_choices.csv" using (zl(column("acid.zeta_length"))):(pj(0, column("t_max_leaves_centre"))) with linespoints ls 2, \
     "" using (zl(column("acid.zeta_length"))):(pj(0, column("t_peak"))) with linespoints ls 3, \
     "" using (zl(column("acid.zeta_length"))):(pj(0, column("t_flow_reversal"))) with linespoints ls 1, \
     T_COL with lines ls 4, T_PAPER with lines ls 5
# the common key, above the panels
set key at screen 0.5, screen 0.985 center top horizontal samplen 2 font ",10" maxrows 2
unset border; unset tics; unset xlabel; unset ylabel; unset grid
set lmargin at screen 0.09; set rmargin at screen 0.97; set tmargin at screen 0.98; set bmargin at screen 0.93
set xrange [0:1]; set yrange [0:1]
plot NaN with linespoints ls 1 title "flow reversal at L/2", NaN with linespoints ls 2 title "break-up (max leaves centre)", \
     NaN with linespoints ls 3 title "centre-band peak time", NaN with lines ls 4 title "column's peak 0.82", \
     NaN with lines ls 5 title "paper: 0.5"
unset multiplot

# ---- 3: every run, reversal and break-up against the centre's peak time
set output dir."/fig3_coupling.png"
set terminal pngcairo size 900,560 font "DejaVu Sans,11" linewidth 1.5
reset
set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set lmargin at screen 0.09; set rmargin at screen 0.66
set key outside right top Left reverse samplen 2 spacing 1.2 font ",10"
set xlabel "time of the centre-band peak (τ)"
set ylabel "flow reversal / break-up time (τ)"
set xrange [0.1:1.05]; set yrange [0.1:1.05]
set size ratio -1
files = "fig3_dip fig3_dip_amount fig3_width fig3_gamma fig3_poisson fig3_dip_zeta"
pj(i, v) = column("model.interface_pressure") == i ? v : NaN
set label 1 "paper: reversal, break-up 0.5,\ncentre ≈ column (peak 0.82)" at 0.62, 0.44 font ",9"
set label 2 "Table S1" at 0.33, 0.24 font ",9"
set arrow 1 from 0.35, 0.26 to 0.318, 0.305 lw 1
plot x with lines lc rgb "#888888" dt 2 title "t = t_{peak} (diagonal)", \
     for [i=1:words(files)] dir."/".word(files, i).".csv" using "t_peak":"t_flow_reversal" \
         with points lc rgb "#1f77b4" pt 7 ps 0.9 title (i == 1 ? "flow reversal at L/2" : ""), \
     for [i=1:words(files)] dir."/".word(files, i).".csv" using "t_peak":"t_max_leaves_centre" \
         with points lc rgb "#d62728" pt 5 ps 0.7 title (i == 1 ? "break-up (max leaves centre)" : ""), \
     dir."/fig3_choices.csv" using "t_peak":(pj(0, column("t_flow_reversal"))) with points lc rgb "#1f77b4" pt 7 ps 0.9 notitle, \
     "" using "t_peak":(pj(0, column("t_max_leaves_centre"))) with points lc rgb "#d62728" pt 5 ps 0.7 notitle, \
     "" using "t_peak":(pj(1, column("t_flow_reversal"))) with points lc rgb "#1f77b4" pt 6 ps 1.2 title "reversal, p'(1) = 0", \
     "" using "t_peak":(pj(1, column("t_max_leaves_centre"))) with points lc rgb "#d62728" pt 4 ps 1.0 title "break-up, p'(1) = 0", \
     "+" using (0.8192):(0.5) every ::0::0 with points lc rgb "#ff7f0e" pt 3 ps 3 lw 2 title "the paper's statements"
