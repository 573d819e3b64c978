# particles.gp: particle pictures, one panel per snapshot (a set-up, or the flow at chosen times).
# Input (gnuplot -e):
#   out, fmt, footer            see common.gp
#   title                       page title; n panels, rows x cols; pt<i> the panel titles
#   mode                        'sets': coloured by set (fluid blue / wall grey / body orange)
#                               'field': the fluid coloured by a value, walls and bodies grey
#                               Both are images (the report splats each particle, a disc, on a
#                               grid): rf<i> float values of the fluid (NaN: none; unused by
#                               'sets'), rs<i> RGBA of the particles not coloured by value; nx, ny
#                               pixels, px pixel size [m], ox, oy the centre of the lower-left pixel
#   o<i>                        body outlines of the panel (polylines, x y), or '' for none
#   cblabel, cbmin, cbmax       the colour scale of 'field'
#   xmin xmax ymin ymax         the view (data units, m)
#   probes                      file of probe markers (x y "name") or ''
#   haswall, hasbody            1 when the case has walls / bodies (the legend of 'sets')
load plotdir.'/common.gp'
set datafile separator whitespace
set size ratio -1
set xrange [xmin:xmax]
set yrange [ymin:ymax]
set xlabel 'x [m]' offset 0,0.5
set ylabel 'y [m]' offset 1.5,0
set tics font ',10'
set grid front lc rgb '#cccccc' lw 0.5
unset grid
set style fill solid 1.0 noborder
rows = opt("rows", 1); cols = opt("cols", 1)
probes = opt("probes", '')
if (mode eq 'field') {
  set palette defined (0 '#30123b', 0.1 '#4145ab', 0.2 '#4675ed', 0.3 '#39a2fc', 0.4 '#1bcfd4', 0.5 '#24eca6', \
                       0.6 '#61fc6c', 0.7 '#a4fc3b', 0.8 '#d1e834', 0.9 '#f3c63a', 0.95 '#fe9b2d', 1 '#f36315')
  set cbrange [cbmin:cbmax]
  set cblabel cblabel
  set colorbox user origin screen 0.915, screen 0.2 size screen 0.015, screen 0.6
  set cbtics font ',9'
  right = 0.89
} else {
  unset colorbox
  right = 0.97
}
set style textbox opaque noborder margins 1,1
haswall = opt("haswall", 1); hasbody = opt("hasbody", 0)
if (n > 1) {
  set multiplot layout rows, cols title title font ',14' margins screen 0.06, screen right, screen 0.08, screen 0.9 spacing screen 0.05, screen 0.09
}
do for [i=1:n] {
  if (n > 1) { set title value("pt".i) font ',11' } else { set title title . "\n" . value("pt".i) font ',14' }
  if (i > 1) { unset label 99 }
  ol = opt("o".i, '')
  if (i == 1 && mode eq 'sets') { set key outside right top vertical font ',12' samplen 1 spacing 1.6 } else { unset key }
  img = sprintf("binary array=(%d,%d) dx=%.10g dy=%.10g origin=(%.10g,%.10g)", nx, ny, px, px, ox, oy)
  if (mode eq 'sets') {
    cmd = sprintf("plot value('rs%d') %s format='%s' with rgbalpha notitle, ", i, img, '%uchar')
    cmd = cmd . "keyentry with points pt 7 ps 2 lc rgb '#3a7dd8' title 'fluid', "
    if (haswall) { cmd = cmd . "keyentry with points pt 7 ps 2 lc rgb '#8c8c8c' title 'wall', " }
    if (hasbody) { cmd = cmd . "keyentry with points pt 7 ps 2 lc rgb '#e6550d' title 'body', " }
    if (probes ne '') { cmd = cmd . "probes using 1:2 with points pt 3 ps 2.5 lw 2.5 lc rgb '#000000' title 'probe', probes using 1:2:3 with labels right offset -1.5,1.2 font ',12' boxed notitle, " }
  } else {
    cmd = sprintf("plot value('rf%d') %s format='%s' with image notitle, ", i, img, '%float')
    cmd = cmd . sprintf("value('rs%d') %s format='%s' with rgbalpha notitle, ", i, img, '%uchar')
  }
  if (ol ne '') { cmd = cmd . sprintf("value('o%d') using 1:2 with lines lw 1.5 lc rgb '#000000' notitle, ", i) }
  cmd = cmd[1:strlen(cmd)-2]
  eval cmd
}
if (n > 1) { unset multiplot }
