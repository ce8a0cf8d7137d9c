#!/bin/sh
# The benchmark smoke test (meson suite 'bench'): litgl-bench --quick must
# run, print its tables and write a CSV with every section and a PNG.
# Timings are never checked: only that the figures are produced.
set -eu
bench=$1
out=$2
rm -rf "$out"
"$bench" --quick --out "$out" > "$out.log" 2>&1 || { cat "$out.log"; exit 1; }
cat "$out.log"
for section in kernel kernel_isa frame trade overlap trade_adaptive trade_wobble small; do
    grep -q "^$section," "$out/bench.csv" || { echo "bench.csv: no $section rows"; exit 1; }
done
# the PNG signature, and a plot of a sensible size
head -c 8 "$out/litgl-bench.png" | od -An -tx1 | tr -d ' \n' | grep -q '^89504e470d0a1a0a$' ||
    { echo "litgl-bench.png is not a PNG"; exit 1; }
[ "$(wc -c < "$out/litgl-bench.png")" -gt 10000 ] || { echo "litgl-bench.png is too small"; exit 1; }
grep -q "Targets" "$out.log"
grep -q "^# small draws" "$out/bench-plot.dat" || { echo "bench-plot.dat: no small-draw block"; exit 1; }
head -c 8 "$out/litgl-trade.png" | od -An -tx1 | tr -d ' \n' | grep -q '^89504e470d0a1a0a$' ||
    { echo "litgl-trade.png is not a PNG"; exit 1; }
grep -q "Wobble" "$out.log"
echo "bench smoke: CSV and PNG written"
