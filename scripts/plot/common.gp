# common.gp: what every report plot shares (loaded first by each script in scripts/plot/).
# Input variables:  out (the file to write), fmt ('png' or 'pdf'), footer (optional stamp line).
# Pages are A4 landscape; a PNG is the same page at 1600 x 1131 pixels, so both look alike.
if (!exists("fmt")) fmt = 'png'
if (fmt eq 'pdf') {
  set terminal pdfcairo size 29.7cm,21cm font 'Sans,11' linewidth 1 noenhanced
} else {
  set terminal pngcairo size 1600,1131 font 'Sans,11' fontscale 1.9 linewidth 1.9 pointscale 1.9 noenhanced
}
set output out
set encoding utf8
set datafile separator ','
set datafile missing 'nan'

# nl(s): the two characters \n in a string passed with -e stand for a line break.
nl(s) = (nl_p = strstrt(s, '\n'), nl_p == 0 ? s : s[1:nl_p-1] . "\n" . nl(s[nl_p+2:]))
opt(name, fallback) = exists(name) ? value(name) : fallback

# The plot styles a script may ask for by name: results are lines, experiments points,
# analytic or numerical references dashed lines.
wstyle(s) = \
  s eq 'line'     ? 'with lines lw 2.2' : \
  s eq 'thin'     ? 'with lines lw 1.3' : \
  s eq 'dash'     ? 'with lines lw 2 dt (8,5)' : \
  s eq 'dot'      ? 'with lines lw 2 dt (2,4)' : \
  s eq 'sorted'   ? 'smooth unique with lines lw 2 dt (8,5)' : \
  s eq 'circle'   ? 'with points pt 7 ps 1.3' : \
  s eq 'square'   ? 'with points pt 5 ps 1.2' : \
  s eq 'triangle' ? 'with points pt 9 ps 1.3' : \
  s eq 'diamond'  ? 'with points pt 13 ps 1.3' : \
  s eq 'itriangle'? 'with points pt 11 ps 1.3' : \
  s eq 'open'     ? 'with points pt 6 ps 1.0' : \
  s eq 'opensq'   ? 'with points pt 4 ps 1.0' : \
  s eq 'dots'     ? 'with points pt 7 ps 0.35' : \
  s eq 'linespoints' ? 'with linespoints lw 2 pt 7 ps 1.3' : \
  'with lines lw 1.5'

set grid lc rgb '#d9d9d9' lw 0.6
set border lw 1.0
set key opaque box lc rgb '#bbbbbb' samplen 3 spacing 1.15
set style fill solid 1.0 noborder
if (exists("footer")) set label 99 footer at screen 0.99, 0.012 right font ',8' tc rgb '#666666'
