#!/usr/bin/env bash
# Plots the time histories that `srlv simulate --out DIR` wrote: altitude against downrange for the
# ascent and the return, and altitude, speed and dynamic pressure against time. Needs gnuplot.
#   scripts/plot-flight.sh DIR      -> DIR/trajectory.png, DIR/profile.png
set -euo pipefail
dir=$1
command -v gnuplot >/dev/null || { echo "plot-flight: gnuplot is not installed; no plots" >&2; exit 0; }
ascent=$(ls "$dir"/stage*_*.csv 2>/dev/null | sort | tr '\n' ' ')
descent=$(ls "$dir"/descent_*.csv 2>/dev/null | sort | tr '\n' ' ')
plot_list() {  # file list -> gnuplot plot clauses, columns $2 (x) and $3 (y)
  local x=$1 y=$2; shift 2
  local clauses=""
  for f in "$@"; do
    clauses+="'$f' using $x:$y with lines lw 2 title '$(basename "$f" .csv | tr _ ' ')', "
  done
  echo "${clauses%, }"
}
# shellcheck disable=SC2086
gnuplot <<GP
set datafile separator ','
set terminal pngcairo size 1100,650 font ',10'
set output '$dir/trajectory.png'
set title 'Altitude against downrange'
set xlabel 'downrange [km]'; set ylabel 'altitude [km]'; set grid; set key outside right
plot $(plot_list '(column(19))' '(column(9)/1000)' $ascent $descent)
set output '$dir/profile.png'
set multiplot layout 3,1 title 'Time histories'
set key off; set xlabel 'time [s]'
set title 'Altitude against time'; set ylabel 'altitude [km]'; plot $(plot_list 1 '(column(9)/1000)' $ascent $descent)
set title 'Speed against time'; set ylabel 'speed [m/s]'; plot $(plot_list 1 10 $ascent $descent)
set title 'Dynamic pressure against time'; set ylabel 'dynamic pressure [kPa]'; plot $(plot_list 1 '(column(20)/1000)' $ascent $descent)
unset multiplot
GP
echo "plot-flight: $dir/trajectory.png, $dir/profile.png"
