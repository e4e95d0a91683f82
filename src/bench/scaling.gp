# Scaling charts from scaling.sh's scaling.csv: the film's cost against nx and against its z
# cells (scaling_film.png), the column's against its cells (scaling_column.png), log-log with
# least-squares power laws (gnuplot's fit on log10 of both) whose exponents are in the keys
# and in scaling_fits.csv. Top panels: instructions of a run to t_run (callgrind), the same
# per time step without the set-up (the one-step run's instructions), CPU time to t_end
# (right axis); bottom: max RSS and the time steps to t_end and t_run.
# Called with dir set (gnuplot -e "dir='...'"); writes beside the CSV.
f = dir."/scaling.csv"
set datafile separator ","
set fit quiet nolog
set logscale xy
set logscale y2
set grid lc rgb "#dddddd"
set key below Left reverse samplen 2 font ",9" spacing 1.1 noenhanced maxrows 3 height 1
set terminal pngcairo size 1100,900 font "DejaVu Sans,10" enhanced
C_RUN = "#1f77b4"; C_STEP = "#ff7f0e"; C_CPU = "#2ca02c"; C_RSS = "#d62728"; C_N = "#9467bd"

sel(s) = strcol(1) eq s
xcol(s) = s eq "film_nx" ? 2 : 6
per_step = "(column(8) - column(7)) / (column(9) - 1)"
# the settings of the runs, from the first data row of each geometry
stats f using (sel("film_nx") ? column(14) : 1/0):(sel("film_nx") ? column(15) : 1/0) nooutput
t_run_film = STATS_min_x; t_end_film = STATS_min_y
stats f using (sel("column") ? column(14) : 1/0) nooutput
t_run_col = STATS_min

# column(c) of sweep S's rows with x >= XMIN, other rows undefined (skipped by fit and plot)
in_fit(c) = sel(S) && column(xcol(S)) >= XMIN ? column(c) : 1/0
X_ = "(sel(S) ? column(xcol(S)) : 1/0)"
print_fit = 'print sprintf("%s,%s,%.3f,%.4g,%d", S, NAME, b_, XMIN, STATS_records)'
set print dir."/scaling_fits.csv"
print "sweep,quantity,exponent,fitted_from,points"
# FIT (S, NAME, Y, XMIN set): log10 y = a_ + b_ log10 x over sweep S's points with x >= XMIN;
# keeps a_ and b_ as a_S_NAME and b_S_NAME and prints a row of scaling_fits.csv
FIT = 'a_ = 1; b_ = 1; stats f using (in_fit(xcol(S))) nooutput; '.\
      'fit a_ + b_ * x f using (log10(in_fit(xcol(S)))):(log10(@Y)) via a_, b_; '.\
      'eval sprintf("a_%s_%s = %.17g; b_%s_%s = %.17g", S, NAME, a_, S, NAME, b_); eval print_fit'
line(s, n, x) = 10 ** (value("a_".s."_".n) + value("b_".s."_".n) * log10(x))
ex(s, n) = sprintf("exponent %.2f", value("b_".s."_".n))
do for [S in "film_nx film_z column"] {
    # the column's fixed costs (the process's start) hide its arithmetic on small grids
    stats f using @X_ nooutput
    XMIN = S eq "column" ? STATS_max / 16 : 0
    if (S eq "column") { xmin_column = XMIN }
    NAME = "run"; Y = "column(8)"; eval FIT
    NAME = "step"; Y = per_step; eval FIT
    NAME = "cpu"; Y = "column(10)"; eval FIT
    NAME = "rss"; Y = "column(13)"; eval FIT
}
set print

# tics at the sweep's own grids (each twice the last)
tics = 'stats f using @X_ nooutput; set xtics STATS_min, 2; set mxtics default'
# cost (S, TITLE, X, T_RUN, T_END, TIME set): the top panel of sweep S
cost = 'eval tics; set title TITLE; set xlabel X; set ylabel "instructions"; '.\
    'set y2label sprintf("%s to t = %g (s)", TIME, T_END); '.\
    'set ytics nomirror; set y2tics; set format y "10^{%L}"; set format y2 "%g"; '.\
    'plot f using @X_:8 with points pt 7 lc rgb C_RUN '.\
    '       title sprintf("instructions, t <= %g: %s", T_RUN, ex(S, "run")), '.\
    '  line(S, "run", x) with lines lc rgb C_RUN notitle, '.\
    '  f using @X_:(@per_step) with points pt 5 lc rgb C_STEP '.\
    '    title sprintf("instructions a step (no set-up): %s", ex(S, "step")), '.\
    '  line(S, "step", x) with lines lc rgb C_STEP notitle, '.\
    '  f using @X_:10 axes x1y2 with points pt 9 ps 1.2 lc rgb C_CPU '.\
    '    title sprintf("%s, t <= %g (right): %s", TIME, T_END, ex(S, "cpu")), '.\
    '  line(S, "cpu", x) axes x1y2 with lines dashtype 2 lc rgb C_CPU notitle'
# memory (S, X set): the bottom panel of sweep S; the steps to t_run only where they differ
memory = 'eval tics; set title ""; set xlabel X; set ylabel "max RSS (MB)"; '.\
    'set y2label "time steps"; set format y "%g"; '.\
    'plot f using @X_:(column(13) / 1024.) with linespoints pt 7 lc rgb C_RSS '.\
    '       title sprintf("max RSS, t <= %g: %s", T_END, ex(S, "rss")), '.\
    '  f using @X_:12 axes x1y2 with linespoints pt 5 dashtype 2 lc rgb C_N '.\
    '    title sprintf("time steps, t <= %g (right)", T_END), '.\
    '  f using (T_RUN != T_END ? @X_ : 1/0):9 axes x1y2 with linespoints pt 4 dashtype 3 lc rgb C_N '.\
    '    title (T_RUN != T_END ? sprintf("time steps, t <= %g (right)", T_RUN) : "")'
set autoscale xfix
set offsets graph 0.05, graph 0.05, 0, 0

set output dir."/scaling_film.png"
set multiplot layout 2,2 \
    title "film (strong\\_acid, full Biot, one thread): cost against the grid" font ",11"
T_RUN = t_run_film; T_END = t_end_film; TIME = "CPU time"
S = "film_nx"; TITLE = "against nx (36 + 90 z cells)"; X = "nx (points in x; nx/2 Fourier modes)"
eval cost
S = "film_z"; TITLE = "against z cells (gel and supernatant scaled together)"
X = "z cells (gel + supernatant)"
stats f using (sel(S) ? column(2) : 1/0) nooutput
TITLE = TITLE.sprintf(", nx = %d", STATS_min)
eval cost
S = "film_nx"; X = "nx"
eval memory
S = "film_z"; X = "z cells"
eval memory
unset multiplot

set output dir."/scaling_column.png"
set terminal pngcairo size 1100,520 font "DejaVu Sans,10" enhanced
set multiplot layout 1,2 title sprintf("column (strong\\_acid\\_1d, gel : supernatant cells ".\
    "32 : 76): cost against the cells; fits over >= %g cells", xmin_column) font ",11"
S = "column"; X = "cells (gel + supernatant)"; T_RUN = t_run_col; T_END = t_run_col; TIME = "CPU time"
TITLE = "cost (a whole process)"
eval cost
eval memory
unset multiplot
