#!/bin/sh
# passthrough.sh: litgl's pass-through overhead as instructions per frame.
#
#     tools/bench/passthrough.sh [BUILD]      (default: build)
#
# Runs the unlit probe (bench-passthrough, linked to litgl, forwarding every
# call; bench-passthrough-mesa, the same program without litgl) under
# valgrind's callgrind for 2 and for 5 frames of each scene, with llvmpipe's
# rasterizer threads off, and prints the instructions of one frame
# ((I5 - I2) / 3, so start-up and shader compilation cancel) and litgl's
# share.  Instruction counts do not depend on the machine's load.
set -eu
build=${1:-build}
command -v valgrind >/dev/null || { echo "passthrough.sh: needs valgrind (apt-get install valgrind)" >&2; exit 1; }
count() { # program scene tess frames
    LP_NUM_THREADS=0 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 |
        sed -n 's/.*Collected : *\([0-9]*\).*/\1/p'
}
printf '| scene | Mesa alone, instructions/frame | through litgl | overhead |\n| --- | --- | --- | --- |\n'
for spec in "teapots 14" "bunny 0" "sphere 200"; do
    set -- $spec
    m2=$(count "$build/tools/bench-passthrough-mesa" "$1" "$2" 2)
    m5=$(count "$build/tools/bench-passthrough-mesa" "$1" "$2" 5)
    l2=$(count "$build/tools/bench-passthrough" "$1" "$2" 2)
    l5=$(count "$build/tools/bench-passthrough" "$1" "$2" 5)
    awk -v s="$1" -v m2="$m2" -v m5="$m5" -v l2="$l2" -v l5="$l5" 'BEGIN {
        m = (m5 - m2) / 3; l = (l5 - l2) / 3
        printf "| %s | %.0f | %.0f | %+.3f%% |\n", s, m, l, 100 * (l - m) / m }'
done
