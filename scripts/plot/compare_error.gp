# compare_error.gp: one figure of a comparison (particula compare), every combination of kernel,
# viscosity and density on the same log-log axes: the error check's value against dx, or against
# the wall time of each run (the cost).
# Input (gnuplot -e):
#   out, fmt, footer    see common.gp
#   title, sub          page title and subtitle (\n = new line)
#   file                data: one index block per combination, columns x value (x: dx or wall s)
#   n                   the number of combinations; t<i> the title of combination i
#   xl, yl              axis labels
#   tol                 the check's tolerance, drawn as a horizontal line (NaN: none)
#   xt                  optional: the x tics, comma-separated (the resolutions)
load plotdir.'/common.gp'
set datafile separator whitespace
set logscale xy
set format x '%.3g'
set format y '%.2g'
set xlabel xl
set ylabel yl
set label 2 nl(sub) at screen 0.02, screen 0.925 left font ',10'
set label 1 title at screen 0.02, screen 0.965 left font ',15'
set tmargin at screen 0.86
set bmargin at screen 0.1
set lmargin at screen 0.08
set rmargin at screen 0.66
set key outside right top font ',8' spacing 1.0 samplen 2.5
# Many combinations (a whole matrix, 40): a smaller key in two columns beside a narrower plot.
if (n > 20) {
  set rmargin at screen 0.37
  set key outside right top font ',6.5' spacing 0.8 samplen 1.5 maxrows (n + 2) / 2 + 1
}
# The data's own range on the x axis (a log axis otherwise widens to whole decades), with a
# tic at each value given in xt (the resolutions), where the range is less than a decade.
set autoscale xfix
set offsets graph 0.06, graph 0.06, 0, 0
if (exists("xt")) eval('set xtics ('.xt.')')
colours = '#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e #8c564b #e377c2 #17becf'
colour(i) = word(colours, (i - 1) % 8 + 1)
tolerance = opt("tol", NaN)
if (tolerance == tolerance && tolerance > 0) {
  plot for [i=1:n] file index (i - 1) using 1:2 with linespoints lw 1.8 lc rgb colour(i) pt ((i - 1) / 8 + 5) ps 1.1 title value("t".i), \
       tolerance with lines lw 1.3 dt (3,3) lc rgb '#000000' title 'tolerance'
} else {
  plot for [i=1:n] file index (i - 1) using 1:2 with linespoints lw 1.8 lc rgb colour(i) pt ((i - 1) / 8 + 5) ps 1.1 title value("t".i)
}
