# One colour and point type per method, the same in every benchmark chart (loaded by
# work_precision.gp and convergence.gp). Colours: the ten of matplotlib's "tab10", so no two
# of the nine methods share one; a method not listed gets grey and a plus.
METHODS = "esdirk32 esdirk32_fixed bdf1 bdf2 cn imex strang euler cvode_bdf"
COLOURS = "#1f77b4 #ff7f0e #2ca02c #d62728 #9467bd #8c564b #e377c2 #bcbd22 #17becf"
POINTS = "7 5 9 11 13 15 6 8 10"
do for [i = 1:words(METHODS)] { eval sprintf("mi_%s = %d", word(METHODS, i), i) }
mi(m) = exists("mi_".m) ? value("mi_".m) : 0
mc(m) = mi(m) > 0 ? word(COLOURS, mi(m)) : "#444444"
mp(m) = mi(m) > 0 ? int(word(POINTS, mi(m))) : 1
# in_csv(FILE, EXTRA) sets IN_CSV to the methods of METHODS and EXTRA (the binary's list) that
# have a row in FILE, so a chart shows every method its CSV has, whichever methods this
# gelview-bench was built with (a CSV from a build with CVODE keeps its cvode_bdf line).
in_csv = 'IN_CSV = ""; do for [m_ in METHODS." ".EXTRA] { if (strstrt(" ".IN_CSV." ", " ".m_." ") == 0) { stats FILE using (strcol(2) eq m_ ? 1 : 0) nooutput; if (STATS_sum > 0) { IN_CSV = IN_CSV.(IN_CSV eq "" ? "" : " ").m_ } } }'
