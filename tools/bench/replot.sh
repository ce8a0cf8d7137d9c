#!/bin/sh
# replot.sh FULL.csv SMALL.csv OUT.png
#
# litgl-bench's four-panel plot (kernel, frames, the trade, small draws)
# drawn again from two runs' CSV files: FULL.csv of a whole run (its
# kernel, frame and trade rows) and SMALL.csv of a `litgl-bench --small`
# run (its small rows), for when the small-draw scene is re-measured
# without repeating the whole benchmark.  The panels are litgl-bench's own
# (tools/litgl-bench.c, plot()); the figures are the CSV rows as written.
set -eu
if [ $# -ne 3 ]; then
    echo "usage: replot.sh FULL.csv SMALL.csv OUT.png" >&2
    exit 2
fi
full=$1 small=$2 out=$3
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT

# CSV fields: section,subject,mode,precision,isa,metric,value; the subject
# is quoted and may hold commas, so fields are counted from the end.
awk -F, '
function val() { return $NF }
function metric() { return $(NF - 1) }
function isa() { return $(NF - 2) }
function prec() { return $(NF - 3) }
function mode() { return $(NF - 4) }
function subject(   s, i) { s = $2; for (i = 3; i <= NF - 5; i++) s = s "," $i; gsub(/"/, "", s); return s }
FNR == 1 { next }
FILENAME == ARGV[1] && $1 == "kernel" {
    k = subject(); if (!(k in kseen)) { kseen[k] = 1; korder[nk++] = k }; kv[k, prec()] = val()
}
FILENAME == ARGV[1] && $1 == "frame" && metric() == "frame_ms" {
    s = subject(); if (!(s in sseen)) { sseen[s] = 1; sorder[ns++] = s }; fv[s, mode()] = val()
}
FILENAME == ARGV[1] && $1 == "trade" && metric() == "vertex_error_max_levels" { ve[prec()] = val() }
FILENAME == ARGV[1] && $1 == "trade" && metric() == "image_error_mean_levels" { ie[mode()] = val() }
FILENAME == ARGV[2] && $1 == "small" && metric() == "frame_cpu_ms" {
    p = prec(); if (!(p in pseen)) { pseen[p] = 1; porder[np++] = p }; sv[p, mode()] = val(); ssub = subject()
}
END {
    short["1 directional diffuse"] = "1 dir. diffuse"; short["1 positional specular"] = "1 pos. specular"
    short["8 positional specular, attenuation, spots"] = "8 pos. spec+att+spot"
    print "# kernel: configuration fast float double (G vertex.lights/s)"
    for (i = 0; i < nk; i++) { k = korder[i]; printf "\"%s\" %s %s %s\n", (k in short ? short[k] : k), kv[k, "fast"], kv[k, "float"], kv[k, "double"] }
    print "\n\n# frames: scene MesaUnlit MesaLit fast float double (ms)"
    for (i = 0; i < ns; i++) { s = sorder[i]; printf "\"%s\" %s %s %s %s %s\n", s, fv[s, "Mesa unlit"], fv[s, "Mesa lit"], fv[s, "litgl fast"], fv[s, "litgl float"], fv[s, "litgl double"] }
    print "\n\n# trade: name frame_ms vertex_error_max image_error_mean (levels)"
    sph = "sphere, 8 lights"
    split("fast float double", pr, " ")
    for (i = 1; i <= 3; i++) { e = ve[pr[i]] + 0 > 1e-6 ? ve[pr[i]] : 1e-6; printf "\"litgl %s\" %s %s %s\n", pr[i], fv[sph, "litgl " pr[i]], e, ie["litgl " pr[i]] }
    printf "\"Mesa\" %s NaN %s\n", fv[sph, "Mesa lit"], ie["Mesa lit"]
    print "\n\n# small draws: path MesaUnlit MesaLit litglLit (CPU ms per frame)"
    for (i = 0; i < np; i++) { p = porder[i]; printf "\"%s\" %s %s %s\n", p, sv[p, "Mesa unlit"], sv[p, "Mesa lit"], sv[p, "litgl lit"] }
    print ssub > "/dev/stderr"
}' "$full" "$small" > "$dir/bench-plot.dat" 2> "$dir/subject"

isa=$(awk -F, '$1 == "kernel" { print $(NF - 2); exit }' "$full")
subject=$(cat "$dir/subject")
cat > "$dir/bench.gp" <<EOF
set terminal pngcairo size 2000,480 font 'sans,10'
set output '$out'
set multiplot layout 1,4
set style data histograms
set style histogram clustered gap 1
set style fill solid 0.8 border -1
set grid ytics
set key top left
set title 'kernel throughput, one core ($isa)'
set ylabel 'G vertex.lights / s'
set yrange [0:*]
set xtics rotate by -15
plot '$dir/bench-plot.dat' index 0 using 2:xtic(1) title 'fast', '' index 0 using 3 title 'float', '' index 0 using 4 title 'double'
set title 'frame time (512x512)'
set ylabel 'ms'
set yrange [*:*]
set logscale y
plot '$dir/bench-plot.dat' index 1 using 2:xtic(1) title 'Mesa unlit', '' index 1 using 3 title 'Mesa lit', '' index 1 using 4 title 'litgl fast', '' index 1 using 5 title 'litgl float', '' index 1 using 6 title 'litgl double'
unset logscale y
set style data points
set xtics norotate
set title 'the trade: 8-light sphere'
set xlabel 'frame ms'
set ylabel 'error, 8-bit levels'
set logscale y
set key bottom right
plot '$dir/bench-plot.dat' index 2 using 2:3 with points pt 7 ps 1.5 title 'per vertex, max vs double reference', '' index 2 using 2:4 with points pt 5 ps 1.5 title 'per image, mean vs Phong oracle', '' index 2 using 2:4:1 with labels offset 0,1 notitle
unset logscale y
unset xlabel
set style data histograms
set key top left
set title '$subject, one core'
set ylabel 'CPU ms per frame'
set yrange [0:*]
plot '$dir/bench-plot.dat' index 3 using 2:xtic(1) title 'Mesa unlit', '' index 3 using 3 title 'Mesa lit', '' index 3 using 4 title 'litgl lit'
unset multiplot
EOF
gnuplot "$dir/bench.gp"
