#!/usr/bin/env python3
"""Mutation pass over litgl's C sources: does some test fail when the code
is wrong?

Each mutant is one small change to one line of a C file -- a comparison
flipped, a row and a column index swapped, a term dropped, a constant
changed, && and || exchanged -- applied alone in a scratch copy of the tree
(never in the tree itself), rebuilt incrementally with ninja, and run
against the chosen test suites, fastest test first, until a test fails
(killed) or all pass (survived).  A mutant that does not compile is
stillborn and not counted.  Every mutant has a time bound for its build
and for its tests; a mutant whose tests run out of time counts as killed
(a hang is a failure), and is listed as such.

    tests/mutation/run.py [--src src/light src/state src/vertex]
        [--suites unit gl] [--sample N] [--seed S] [--timeout SEC]
        [--scratch DIR] [--list] [--only ID...] [--out FILE]
    tests/mutation/run.py --self-check

--list prints the mutants (ID, place, change) without running them;
--sample N runs N of them drawn with --seed; --only runs the given IDs.
The report (one line per mutant and the killed/total line) goes to stdout
and, with --out, to FILE.  --self-check tests the mutation operators on a
built-in snippet (no build): meson runs it in the `mutation` suite.
"""
import argparse
import json
import os
import random
import re
import shutil
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

# ---- the operators ----

COMPARISONS = [("<=", ">"), (">=", "<"), ("==", "!="), ("!=", "=="), ("<", ">="), (">", "<=")]
# a comparison operator standing alone (not <<, >>, ->, <=, a template-ish <...>)
CMP_RE = re.compile(r"(?<![<>=!\-])(<=|>=|==|!=|<|>)(?![<>=])")
LOGIC_RE = re.compile(r"(&&|\|\|)")
# [a][b] with simple index expressions
INDEX2_RE = re.compile(r"\[([A-Za-z_]\w*|\d+)\]\[([A-Za-z_]\w*|\d+)\]")
# [x * 4 + y]: a column-major element
INDEX_CM_RE = re.compile(r"\[([A-Za-z_]\w*) \* (\d+) \+ ([A-Za-z_]\w*)\]")
# `+ operand` / `- operand` where operand ends before a lower-precedence token
OPERAND = r"(?:[A-Za-z_][\w.]*(?:->\w+)*(?:\[[^\[\]]*\])*(?:\([^()]*\))?|\d[\w.]*)"
PRODUCT = OPERAND + r"(?: [*/] " + OPERAND + r")*"
TERM_RE = re.compile(r" ([+-]) (" + PRODUCT + r")(?=\s*[);,\]]| [+-] )")
NUMBER_RE = re.compile(r"(?<![\w.])(\d+\.\d*(?:[eE][+-]?\d+)?f?|\d+(?:[eE][+-]?\d+)f?|\d+)(?![\w.])")


def strip_line(line):
    """The line with string/char literals and comments blanked (same
    length), so operators inside them are not mutated."""
    out = list(line)
    i, n = 0, len(line)
    while i < n:
        ch = line[i]
        if ch in "\"'":
            j = i + 1
            while j < n and line[j] != ch:
                j += 2 if line[j] == "\\" else 1
            for k in range(i, min(j + 1, n)):
                out[k] = " "
            i = j + 1
        elif line.startswith("//", i):
            for k in range(i, n):
                out[k] = " "
            break
        elif line.startswith("/*", i):
            j = line.find("*/", i + 2)
            j = n if j < 0 else j + 2
            for k in range(i, j):
                out[k] = " "
            i = j
        else:
            i += 1
    return "".join(out)


def changed_constant(text):
    if re.fullmatch(r"\d+", text):
        return str(int(text) + 1)
    suffix = "f" if text.endswith("f") else ""
    value = float(text.rstrip("f"))
    new = 0.5 if value == 0.0 else value * 2.0
    return repr(new) + suffix


def line_mutants(line, constants=True):
    """(column, old, new, operator) for one line of C; constants=False
    leaves numbers alone (headers: array sizes and enum values)."""
    code = strip_line(line)
    s = code.strip()
    if not s or s.startswith("#") or s.startswith("*"):
        return []
    found = []
    for m in CMP_RE.finditer(code):
        op = m.group(1)
        new = dict(COMPARISONS)[op]
        found.append((m.start(), op, new, "flip-comparison"))
    for m in LOGIC_RE.finditer(code):
        found.append((m.start(), m.group(1), "||" if m.group(1) == "&&" else "&&", "swap-logic"))
    for m in INDEX2_RE.finditer(code):
        if m.group(1) != m.group(2):
            found.append((m.start(), m.group(0), "[%s][%s]" % (m.group(2), m.group(1)), "swap-index"))
    for m in INDEX_CM_RE.finditer(code):
        a, k, b = m.groups()
        if a != b:
            found.append((m.start(), m.group(0), "[%s * %s + %s]" % (b, k, a), "swap-index"))
    for m in TERM_RE.finditer(code):
        found.append((m.start(), m.group(0), "", "drop-term"))
    for m in NUMBER_RE.finditer(code) if constants else ():
        # not array sizes in declarations, not shift counts
        before = code[:m.start()].rstrip()
        if before.endswith("<<") or before.endswith(">>"):
            continue
        found.append((m.start(), m.group(0), changed_constant(m.group(0)), "change-constant"))
    return found


def file_mutants(rel, text):
    out = []
    in_comment = False
    for no, line in enumerate(text.split("\n"), 1):
        stripped = line.strip()
        if in_comment:
            if "*/" in stripped:
                in_comment = False
            continue
        if stripped.startswith("/*") and "*/" not in stripped:
            in_comment = True
            continue
        for col, old, new, op in line_mutants(line, constants=not rel.endswith(".h")):
            assert line[col:col + len(old)] == old
            out.append({"file": rel, "line": no, "col": col, "old": old, "new": new, "op": op})
    return out


def all_mutants(dirs):
    muts = []
    for d in dirs:
        for dirpath, _, files in sorted(os.walk(os.path.join(ROOT, d))):
            for f in sorted(files):
                if not f.endswith(".c") and not f.endswith(".h"):
                    continue
                path = os.path.join(dirpath, f)
                rel = os.path.relpath(path, ROOT)
                with open(path) as fh:
                    muts.extend(file_mutants(rel, fh.read()))
    for i, m in enumerate(muts):
        m["id"] = i
    return muts


def apply(text, m):
    lines = text.split("\n")
    line = lines[m["line"] - 1]
    c = m["col"]
    assert line[c:c + len(m["old"])] == m["old"]
    lines[m["line"] - 1] = line[:c] + m["new"] + line[c + len(m["old"]):]
    return "\n".join(lines)


def stratified_sample(muts, n, seed):
    """n mutants, as evenly as possible over the operators (there are far
    more constants than index swaps), in file order."""
    rng = random.Random(seed)
    by_op = {}
    for m in muts:
        by_op.setdefault(m["op"], []).append(m)
    for group in by_op.values():
        rng.shuffle(group)
    chosen = []
    while len(chosen) < min(n, len(muts)):
        for op in sorted(by_op):
            if by_op[op] and len(chosen) < n:
                chosen.append(by_op[op].pop())
    return sorted(chosen, key=lambda m: m["id"])


def describe(m):
    return "%s:%d: %s: '%s' -> '%s'" % (m["file"], m["line"], m["op"], m["old"], m["new"])


# ---- running ----

def sh(cmd, cwd, timeout, env=None):
    """(returncode, output); returncode None on timeout (the process group
    is killed)."""
    p = subprocess.Popen(cmd, cwd=cwd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         start_new_session=True)
    try:
        out, _ = p.communicate(timeout=timeout)
        return p.returncode, out.decode(errors="replace")
    except subprocess.TimeoutExpired:
        os.killpg(p.pid, 9)
        p.communicate()
        return None, ""


def prepare_scratch(scratch):
    """A copy of the tree (sources only) at scratch, configured once.  The
    tests read ../shared/data beside the tree: a link to it beside the
    copy."""
    # normalized: the symlink is made before scratch itself exists
    shared, beside = os.path.join(ROOT, "..", "shared"), os.path.abspath(os.path.join(scratch, "..", "shared"))
    if os.path.isdir(shared) and not os.path.exists(beside):
        os.makedirs(os.path.dirname(beside), exist_ok=True)
        os.symlink(os.path.realpath(shared), beside)
    if not os.path.isdir(os.path.join(scratch, "build")):
        os.makedirs(scratch, exist_ok=True)
        tar = subprocess.Popen(["tar", "cf", "-", "--exclude=./build", "--exclude=./build-*", "--exclude=./.git",
                                "."], cwd=ROOT, stdout=subprocess.PIPE)
        subprocess.check_call(["tar", "xf", "-"], cwd=scratch, stdin=tar.stdout)
        tar.wait()
        subprocess.check_call(["meson", "setup", "build"], cwd=scratch, stdout=subprocess.DEVNULL)
    rc, out = sh(["ninja", "-C", "build"], scratch, 3600)
    if rc != 0:
        sys.exit("the unmutated scratch tree does not build:\n" + out[-2000:])


def suite_tests(scratch, suites, max_seconds, names=None):
    """The tests of the suites, as (name, cmd, env, cwd), fastest first
    (each timed once on the unmutated tree, which must pass them; the times
    are kept in scratch/baseline.json for the next run), without those
    slower than max_seconds (0: all)."""
    out = subprocess.check_output(["meson", "introspect", "--tests", "build"], cwd=scratch)
    tests = []
    for t in json.loads(out):
        if not set(suites) & {s.split(":")[-1] for s in t["suite"]} or (names and t["name"] not in names):
            continue
        env = dict(os.environ)
        env.update(t.get("env") or {})
        tests.append({"name": t["name"], "cmd": t["cmd"], "env": env, "cwd": t.get("workdir") or
                      os.path.join(scratch, "build"), "timeout": t.get("timeout") or 300})
    cache_path = os.path.join(scratch, "baseline.json")
    cache = json.load(open(cache_path)) if os.path.exists(cache_path) else {}
    for t in tests:
        if t["name"] in cache:
            t["seconds"] = cache[t["name"]]
            continue
        start = time.time()
        rc, out = sh(t["cmd"], t["cwd"], t["timeout"], t["env"])
        t["seconds"] = cache[t["name"]] = time.time() - start
        if rc != 0:
            sys.exit("test %s fails on the unmutated tree:\n%s" % (t["name"], out[-2000:]))
    with open(cache_path, "w") as fh:
        json.dump(cache, fh)
    tests = [t for t in tests if not max_seconds or t["seconds"] <= max_seconds]
    tests.sort(key=lambda t: t["seconds"])
    return tests


def targets(scratch, tests):
    """What the tests run: the library and the test programs (not the
    whole tree: tools and benchmarks need not be rebuilt per mutant)."""
    build = os.path.join(scratch, "build")
    out = {os.path.relpath(os.path.realpath(os.path.join(build, "src", "liblitgl.so")), build)}
    for t in tests:
        for arg in t["cmd"]:
            real = os.path.realpath(arg) if os.path.isabs(arg) else ""
            if real.startswith(os.path.realpath(build) + os.sep) and os.path.isfile(real):
                out.add(os.path.relpath(real, os.path.realpath(build)))
    return sorted(out)


def run_mutant(scratch, m, tests, timeout):
    path = os.path.join(scratch, m["file"])
    with open(path) as fh:
        original = fh.read()
    deadline = time.time() + timeout
    try:
        with open(path, "w") as fh:
            fh.write(apply(original, m))
        rc, _ = sh(["ninja", "-C", "build"] + targets(scratch, tests), scratch, max(10, deadline - time.time()))
        if rc is None:
            return "stillborn", "build timed out"
        if rc != 0:
            return "stillborn", "does not compile"
        for t in tests:
            left = deadline - time.time()
            if left <= 0:
                return "killed", "time bound reached before %s (counted as a hang)" % t["name"]
            rc, _ = sh(t["cmd"], t["cwd"], min(left, 3 * t["seconds"] + 30), t["env"])
            if rc is None:
                return "killed", "%s timed out" % t["name"]
            if rc != 0:
                return "killed", t["name"]
        return "survived", ""
    finally:
        with open(path, "w") as fh:
            fh.write(original)
        # the restored file must be rebuilt before the next mutant's build
        # can be trusted: ninja sees the new mtime
        os.utime(path, None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--src", nargs="+", default=["src/light", "src/state", "src/vertex"])
    ap.add_argument("--suites", nargs="+", default=["unit", "gl"])
    ap.add_argument("--sample", type=int, default=0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=600, help="seconds per mutant, build and tests")
    ap.add_argument("--scratch", default="/tmp/litgl-mutation")
    ap.add_argument("--max-test-seconds", type=float, default=0,
                    help="leave out tests slower than this on the unmutated tree")
    ap.add_argument("--tests", nargs="+", help="only these tests of the suites (by name)")
    ap.add_argument("--budget", type=float, default=0, help="start no mutant after this many seconds")
    ap.add_argument("--list", action="store_true")
    ap.add_argument("--only", type=int, nargs="+")
    ap.add_argument("--out")
    ap.add_argument("--self-check", action="store_true")
    args = ap.parse_args()
    if args.self_check:
        return self_check()
    muts = all_mutants(args.src)
    if args.only:
        chosen = [muts[i] for i in args.only]
    elif args.sample:
        chosen = stratified_sample(muts, args.sample, args.seed)
    else:
        chosen = muts
    if args.list:
        for m in chosen:
            print("%5d %s" % (m["id"], describe(m)))
        print("%d mutants (%d in %s)" % (len(chosen), len(muts), " ".join(args.src)))
        return 0
    prepare_scratch(args.scratch)
    tests = suite_tests(args.scratch, args.suites, args.max_test_seconds, args.tests)
    print("%d tests of %s, %.0f s unmutated" % (len(tests), " ".join(args.suites), sum(t["seconds"] for t in tests)))
    counts = {"killed": 0, "survived": 0, "stillborn": 0}
    lines = []
    began = time.time()
    for m in chosen:
        if args.budget and time.time() - began > args.budget:
            print("budget of %.0f s spent: %d mutants not run" % (args.budget, len(chosen) - sum(counts.values())))
            break
        start = time.time()
        verdict, why = run_mutant(args.scratch, m, tests, args.timeout)
        counts[verdict] += 1
        line = "%-9s %5d %s  [%s] %.0fs" % (verdict, m["id"], describe(m), why, time.time() - start)
        print(line, flush=True)
        lines.append(line)
    # leave the scratch build matching the tree
    sh(["ninja", "-C", "build"], args.scratch, 3600)
    total = counts["killed"] + counts["survived"]
    summary = "killed %d / %d (%d survived, %d stillborn not counted; %d run of %d chosen of %d, seed %d)" % (
        counts["killed"], total, counts["survived"], counts["stillborn"], sum(counts.values()), len(chosen),
        len(muts), args.seed)
    print(summary)
    if args.out:
        with open(args.out, "w") as fh:
            fh.write("\n".join(lines + [summary]) + "\n")
    return 0


# ---- self-check ----

SNIPPET = """/* a comment with a < b */
static double f(const double m[16], double N[3][3], int r, int c)
{
    if (r < 3 && c >= 0)
        N[r][c] = m[c * 4 + r] + 0.5 * m[r];
    return m[r] - 1.0f; // x > y
}
"""


def self_check():
    muts = file_mutants("snippet.c", SNIPPET)
    got = {(m["line"], m["op"], m["old"], m["new"]) for m in muts}
    want = {
        (4, "flip-comparison", "<", ">="),
        (4, "flip-comparison", ">=", "<"),
        (4, "swap-logic", "&&", "||"),
        (4, "change-constant", "3", "4"),
        (4, "change-constant", "0", "1"),
        (5, "swap-index", "[r][c]", "[c][r]"),
        (5, "swap-index", "[c * 4 + r]", "[r * 4 + c]"),
        (5, "change-constant", "0.5", "1.0"),
        (5, "change-constant", "4", "5"),
        (6, "drop-term", " - 1.0f", ""),
        (6, "change-constant", "1.0f", "2.0f"),
    }
    bad = []
    for w in sorted(want - got):
        bad.append("missing mutant %s" % (w,))
    # nothing from comments, the declaration's sizes are allowed, never a
    # mutant inside the comment on line 1 or after //
    for m in muts:
        if m["line"] == 1 or (m["line"] == 6 and m["col"] > SNIPPET.split("\n")[5].index("//")):
            bad.append("mutant inside a comment: %s" % describe(m))
    # every mutant applies to exactly its place and changes the text
    for m in muts:
        if apply(SNIPPET, m) == SNIPPET:
            bad.append("mutant changes nothing: %s" % describe(m))
    # the drop-term mutant of line 5 keeps the expression well formed
    drop5 = [m for m in muts if m["line"] == 5 and m["op"] == "drop-term"]
    if "N[r][c] = m[c * 4 + r];" not in [apply(SNIPPET, m).split("\n")[4].strip() for m in drop5]:
        bad.append("drop-term on line 5: %s" % [apply(SNIPPET, m).split("\n")[4] for m in drop5])
    for b in bad:
        print("FAIL", b)
    print("%d mutants of the snippet, %s" % (len(muts), "FAILED" if bad else "ok"))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
