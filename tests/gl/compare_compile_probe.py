#!/usr/bin/env python3
"""compare_compile_probe.py: run compile-probe on OSMesa alone, under
litgl, and under litgl with LITGL_BYPASS=1, and compare case by case.

Every exported command is called inside a display list being compiled
(see compile_probe.c); the errors GL raises at once, at glEndList and
when the list is called tell whether the command was compiled, executed
at once, or refused, and how it was judged.  litgl must give Mesa's
answer in every case, and bypass must be Mesa exactly.  A case that
crashes or hangs is that case's answer ("died:..."), and the probe is
run again from the next case.

Usage: compare_compile_probe.py --mesa PROBE --litgl PROBE [--only PREFIX,...]
       [--kinds PREFIX,...] [--known FILE] [--save DIR]
Under the sanitizers (tools/dev test) LITGL_PROBE_REFERENCE names the plain
build's Mesa-alone probe, which gives the same answers, and only litgl's
own run is compared: Mesa's contexts, one a case, cost some 20 times more
under ASan's allocator (gaps: 4.9 CPU-s plain, 103 under ASan), and the
bypass run (litgl forwarding every call) is compared in the plain pass;
its path is under the sanitizers in every test that takes Mesa's answer
through LITGL_BYPASS.  There litgl's run forks a case from a context no
case has touched (compile-probe --fork) instead of creating a context a
case: the same starting state, at some 0.6 of the CPU under ASan, where
Mesa's contexts cost the most (compile_probe.c).
Exit status 1 when some case differs (each is listed), except the known
differences FILE names with their reasons ("NAME KIND RUN reason" a line;
a known one that no longer differs is a failure too, so the list stays
true).  A case where Mesa alone crashes is not compared, only counted.
"""

import argparse
import os
import subprocess
import sys


KINDS = None  # --kinds: the case kinds to run, or every kind


def filters(only):
    """The probe's arguments that select commands and kinds."""
    return (["--only", only] if only else []) + (["--kinds", KINDS] if KINDS else [])


# Large blocks from the heap, and the heap's top kept (see run()).
MALLOC_TUNABLES = "glibc.malloc.mmap_threshold=67108864:glibc.malloc.trim_threshold=268435456"

# The key of a failure after the last case: sorted after every case.
AFTER_LAST = 1 << 30


def run(probe, env_extra, only, log, fork=False):
    """{case index: (name, kind, answer)} for every case the probe has."""
    # No rasterizer or lighting threads: a context a case is cheap, and a
    # forking probe has one thread.  GLIBC_TUNABLES: a case that litgl
    # replays through immediate mode makes Mesa allocate its 512 KiB vertex
    # buffer, which glibc maps afresh (and the kernel zeroes page by page)
    # for every context; kept in the heap it is reused: litgl's run took
    # 1.57 times less CPU on glColor* (294 cases), 1.17 on glT* (870), and
    # gave the same 11100 answers.  The sanitizer pass's allocator ignores it.
    env = dict(os.environ, LP_NUM_THREADS="0", LITGL_OVERLAP="0", GLIBC_TUNABLES=MALLOC_TUNABLES, **env_extra)
    results, start = {}, 0
    while True:
        args = [probe, "--start", str(start)] + filters(only) + (["--fork"] if fork else [])
        p = subprocess.run(args, env=env, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL,
                           text=True, check=False)
        last = start - 1
        for line in p.stdout.splitlines():
            f = line.split()
            if len(f) >= 4:
                idx = int(f[0])
                results[idx] = (f[1], f[2], " ".join(f[3:]))
                last = idx
        if p.returncode == 0:
            break
        why = "hang" if p.returncode == -14 else "signal%d" % -p.returncode if p.returncode < 0 \
            else "exit%d" % p.returncode
        # The case after the last line printed is the one that ended it.
        nxt = next_case(probe, last, only)
        if nxt is None:
            # Every case answered, then the process failed: a sanitizer's
            # report at exit (LeakSanitizer's), or a crash tearing down.
            results[AFTER_LAST] = ("(exit)", "-", "died:" + why)
            break
        results[nxt[0]] = (nxt[1], nxt[2], "died:" + why)
        start = nxt[0] + 1
    if log:
        with open(log, "w", encoding="utf-8") as f:
            for k in sorted(results):
                f.write("%d %s %s %s\n" % ((k,) + results[k]))
    return results


def next_case(probe, last, only):
    """(index, name, kind) of the first case after `last` the probe runs."""
    args = [probe, "--start", str(last + 1), "--list"] + filters(only)
    out = subprocess.run(args, stdout=subprocess.PIPE, text=True, check=False).stdout.split()
    return (int(out[0]), out[1], out[2]) if len(out) >= 3 else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mesa", required=True)
    ap.add_argument("--litgl", required=True)
    ap.add_argument("--only")
    ap.add_argument("--only-from", help="a file of command names (handled.txt's form): only these")
    ap.add_argument("--kinds", help="run only these case kinds (prefixes: list,begin,outer; imm only when named)")
    ap.add_argument("--save", help="write each run's answers into this folder")
    ap.add_argument("--known", help="known differences, each with its reason")
    a = ap.parse_args()
    if a.only_from:
        with open(a.only_from, encoding="utf-8") as f:
            names = [w for w in (line.split("#", 1)[0].strip() for line in f) if w]
        a.only = ",".join(([a.only] if a.only else []) + names)
    global KINDS
    KINDS = a.kinds
    known = set()
    if a.known:
        with open(a.known, encoding="utf-8") as f:
            for line in f:
                w = line.split("#", 1)[0].split()
                if len(w) >= 3:
                    known.add((w[0], w[1], w[2]))
    log = (lambda n: os.path.join(a.save, n + ".txt")) if a.save else (lambda n: None)
    if a.save:
        os.makedirs(a.save, exist_ok=True)
    reference = os.environ.get("LITGL_PROBE_REFERENCE")
    mesa = run(reference or a.mesa, {}, a.only, log("mesa"))
    runs = [("litgl", run(a.litgl, {"LITGL_BYPASS": ""}, a.only, log("litgl"), fork=bool(reference)))]
    if not reference:
        runs.append(("bypass", run(a.litgl, {"LITGL_BYPASS": "1"}, a.only, log("bypass"))))
    bad = mesa_crashes = 0
    seen_known = set()
    selected = [p for p in (a.only or "").split(",") if p]
    for label, got in runs:
        for k in sorted(set(mesa) | set(got)):
            m, g = mesa.get(k), got.get(k)
            name, kind = (m or g)[0], (m or g)[1]
            if m and m[2].startswith("died:signal"):
                mesa_crashes += label == "litgl"
                continue
            if m is None or g is None or m[2] != g[2]:
                what = "DIFF %s: %s %s: Mesa %s, %s %s" % (label, name, kind, m[2] if m else "-", label,
                                                          g[2] if g else "-")
                if (name, kind, label) in known:
                    seen_known.add((name, kind, label))
                    print("known " + what)
                else:
                    bad += 1
                    print(what)
    ran = {label for label, _ in runs}
    kinds = [p for p in (a.kinds or "").split(",") if p]
    for k in sorted(known - seen_known):
        if k[2] in ran and (not selected or any(k[0].startswith(p) for p in selected)) and \
                (not kinds or any(k[1].startswith(p) for p in kinds)):
            bad += 1
            print("STALE known difference %s %s %s: litgl now gives Mesa's answer" % k)
    print("%d cases; %d differ from Mesa alone (%d known, listed); %d cases crash Mesa alone, not compared"
          % (len(mesa), bad, len(seen_known), mesa_crashes))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
