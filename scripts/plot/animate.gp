# animate.gp: an animated GIF of a run: the fluid coloured by speed, walls grey, bodies dark grey
# and outlined. Input (gnuplot -e):
#   out, title                  the .gif to write; its title
#   file, solids                the frames as images, one after the other (see particles.gp):
#                               float speeds (NaN: no fluid) and RGBA solids; nx, ny pixels, px the
#                               pixel size [m], ox, oy the centre of the lower-left pixel
#   outlines                    body outlines, one index block per frame
#   n                           frames; time<i> the time of frame i [s]
#   cbmax                       top of the speed scale [m/s]
#   xmin xmax ymin ymax         the view [m]; width, height (pixels); delay (1/100 s per frame)
if (!exists("delay")) delay = 8
if (!exists("width")) width = 800
if (!exists("height")) height = 520
set terminal gif animate delay delay loop 0 optimize size width, height font 'DejaVuSans,11' noenhanced
set output out
set size ratio -1
set xrange [xmin:xmax]
set yrange [ymin:ymax]
set xlabel 'x [m]'
set ylabel 'y [m]'
set palette defined (0 '#30123b', 0.1 '#4145ab', 0.2 '#4675ed', 0.3 '#39a2fc', 0.4 '#1bcfd4', 0.5 '#24eca6', \
                     0.6 '#61fc6c', 0.7 '#a4fc3b', 0.8 '#d1e834', 0.9 '#f3c63a', 0.95 '#fe9b2d', 1 '#f36315')
set cbrange [0:cbmax]
set cblabel '|v| [m/s]'
set style fill solid 1.0 noborder
unset key
do for [i=1:n] {
  set title sprintf('%s   t = %.3f s', title, value("time".i))
  img = sprintf("binary array=(%d,%d) dx=%.10g dy=%.10g origin=(%.10g,%.10g)", nx, ny, px, px, ox, oy)
  eval sprintf("plot file %s skip=%d format='%s' with image, solids %s skip=%d format='%s' with rgbalpha, outlines index %d using 1:2 with lines lw 2 lc rgb '#000000'", \
               img, 4 * nx * ny * (i - 1), '%float', img, 4 * nx * ny * (i - 1), '%uchar', i - 1)
}
unset output
