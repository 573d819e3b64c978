# performance.gp: wall time per particle-step against the particle count, one line per thread
# count, from the data file `particula bench --dat FILE` writes.
# Input (gnuplot -e): file (the .dat), out (the .png), title
#   columns: particles threads particle_steps_per_second ns_per_particle_step
set terminal pngcairo size 900,560 font 'DejaVuSans,11' noenhanced
set output out
set title title
set logscale x
set xlabel 'particles (fluid + wall)'
set ylabel 'wall time per particle-step [ns]'
set yrange [0:*]
set grid
set key top left
set format x '%.0s%c'
plot file using 1:($2 == 1 ? $4 : 1/0) with linespoints lw 2 pt 7 title '1 thread', \
     file using 1:($2 == 2 ? $4 : 1/0) with linespoints lw 2 pt 5 title '2 threads'
