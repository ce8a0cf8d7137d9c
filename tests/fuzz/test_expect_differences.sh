#!/bin/sh
# fuzz-run --expect-differences (fuzz-open's mode): it passes on a run whose
# failures are all differences from Mesa, and fails on a crash (a litgl
# executor that dies after its sequences, standing for a crash in litgl)
# and on a run with no difference left.  Usage: FUZZ_RUN TMPDIR
set -u
run=$1
tmp=$2/expect-differences
rm -rf "$tmp" && mkdir -p "$tmp"
status=0
expect() { # want-status what command...
    want=$1 what=$2
    shift 2
    "$@" >"$tmp/out" 2>&1
    got=$?
    if [ "$got" != "$want" ]; then
        echo "FAIL: $what: exit status $got, expected $want"
        sed 's/^/    /' "$tmp/out"
        status=1
    else
        echo "ok: $what: exit status $got"
    fi
}
exec_dir=$(dirname "$run")
# Seed 1 differs from Mesa (tests/fuzz/README.md); seed 5 compares clean.
expect 0 "differences only" "$run" --seed 1 --calls 1000 --per-sequence 1000 --no-minimize --expect-differences --out "$tmp/a"
expect 1 "no difference left" "$run" --seed 5 --calls 1000 --per-sequence 1000 --no-minimize --expect-differences --out "$tmp/b"
cat >"$tmp/crash" <<SCRIPT
#!/bin/sh
"$exec_dir/fuzz-exec-litgl" "\$@"
kill -SEGV \$\$
SCRIPT
chmod +x "$tmp/crash"
expect 1 "a crash beside the differences" env LITGL_FUZZ_EXECUTOR="$tmp/crash" "$run" --seed 1 --calls 1000 --per-sequence 1000 --no-minimize --expect-differences --out "$tmp/c"
grep -q "crash" "$tmp/out" || { echo "FAIL: the crash is not reported"; status=1; }
exit $status
