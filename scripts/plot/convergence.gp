# convergence.gp: error against dx on log-log axes, one panel per check, with the least-squares
# slope printed and reference slopes 1 and 2 drawn through the coarsest point.
# Input (gnuplot -e):
#   out, fmt, footer            see common.gp
#   title, file                 page title; data file: one index block per panel, columns dx value
#   n, rows, cols               panels and their layout
#   t<i>, yl<i>                 panel title (\n = new line) and y label
#   k<i>, a<i>                  fitted slope and prefactor: value = a dx^k
#   x0<i>, y0<i>                the coarsest point (anchor of the reference slopes)
#   tol<i>, tt<i>               a horizontal tolerance line and its title (tol NaN: none)
#   xlo<i>, xhi<i>, xt<i>       the x range of the panel and its tics (the resolutions, '0.01, 0.005')
#   ylo<i>, yhi<i>, yt<i>       the y range and its tics
load plotdir.'/common.gp'
set datafile separator whitespace
set logscale xy
set format x '%.4g'
set format y '%.2g'
set xlabel 'dx [m]'
set tics font ',10'
set key bottom right font ',9' spacing 1.0 samplen 2.5 width -2
set multiplot layout rows, cols title title font ',14' margins screen 0.07, screen 0.98, screen 0.08, screen 0.88 spacing screen 0.07, screen 0.12
do for [i=1:n] {
  if (i > 1) { unset label 99 }
  set title nl(value("t".i)) font ',10'
  set ylabel value("yl".i) font ',9'
  set xrange [value("xlo".i):value("xhi".i)]
  set yrange [value("ylo".i):value("yhi".i)]
  eval sprintf("set xtics (%s)", value("xt".i))
  yt = value("yt".i)
  if (strlen(yt) > 0) { eval sprintf("set ytics (%s)", yt) } else { set ytics auto }
  k = value("k".i); a = value("a".i); x0 = value("x0".i); y0 = value("y0".i); tol = value("tol".i)
  cmd = sprintf("plot file index %d using 1:2 with linespoints lw 2 pt 7 ps 1.3 lc rgb '#08306b' title 'measured', ", i - 1)
  ft = sprintf('fit: slope %.2f', k)
  cmd = cmd . sprintf("%.10g * x**%.10g with lines lw 1.6 lc rgb '#d62728' title ft, ", a, k)
  cmd = cmd . sprintf("%.10g * (x / %.10g) with lines lw 1.3 dt (8,5) lc rgb '#7f7f7f' title 'slope 1', ", y0, x0)
  cmd = cmd . sprintf("%.10g * (x / %.10g)**2 with lines lw 1.3 dt (2,4) lc rgb '#404040' title 'slope 2', ", y0, x0)
  if (tol == tol) { cmd = cmd . sprintf("%.10g with lines lw 1.3 dt (3,3) lc rgb '#2ca02c' title value('tt%d'), ", tol, i) }
  cmd = cmd[1:strlen(cmd)-2]
  eval cmd
}
unset multiplot
