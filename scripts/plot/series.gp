# series.gp: measured series against their references (one figure).
# Input (gnuplot -e):
#   out, fmt, footer            see common.gp
#   title, sub                  title; subtitle (optional; \n = new line)
#   xlabel, ylabel              axis labels with units
#   n                           number of curves; for curve i:
#     f<i>, x<i>, y<i>          CSV file (header row) and the names of its x and y columns
#     t<i>, s<i>, c<i>          legend title, style name (common.gp: line thin dash dot sorted
#                               circle square triangle diamond open dots ...), colour '#rrggbb'
#   nb; ba<i>, bb<i>, bt<i>     shaded x windows (a check's time window) with their labels
#   nh; h<i>, ht<i>             horizontal lines (a tolerance, a threshold) with legend titles
#   nn; note<i>                 lines printed under the plot (the checks this figure shows)
#   key                         key position (default 'top right'); xmin xmax ymin ymax; logy
load plotdir.'/common.gp'
set title nl(title . (exists("sub") ? '\n' . sub : '')) font ',13'
set xlabel xlabel
set ylabel ylabel
if (!exists("key")) key = 'top right'
set key @key
if (exists("xmin")) set xrange [xmin:]
if (exists("xmax")) set xrange [:xmax]
if (exists("ymin")) set yrange [ymin:]
if (exists("ymax")) set yrange [:ymax]
if (opt("logy", 0)) set logscale y
nn = opt("nn", 0)
set bmargin (nn > 0 ? 5 + 1.3 * nn : 4)
do for [i=1:nn] {
  set label 100+i value("note".i) at screen 0.06, screen (0.012 + 0.025 * (nn - i + 1)) left font ',10'
}
nb = opt("nb", 0)
do for [i=1:nb] {
  set object i rect from first value("ba".i), graph 0 to first value("bb".i), graph 1 behind fc rgb '#ececec' fs solid 1.0 noborder
  set label 200+i value("bt".i) at first (value("ba".i) + value("bb".i)) / 2, graph (0.025 + 0.035 * (i - 1)) center font ',9' tc rgb '#555555'
}
cmd = 'plot '
do for [i=1:n] {
  cmd = cmd . sprintf("value('f%d') using (column(value('x%d'))):(column(value('y%d'))) %s lc rgb value('c%d') title value('t%d'), ", i, i, i, wstyle(value('s'.i)), i, i)
}
nh = opt("nh", 0)
do for [i=1:nh] {
  cmd = cmd . sprintf("value('h%d') with lines lw 1.6 dt (3,3) lc rgb '#555555' title value('ht%d'), ", i, i)
}
cmd = cmd[1:strlen(cmd)-2]
eval cmd
