#!/usr/bin/env python3
"""run.py: piglit under litgl, compared with Mesa's own result (suite 'piglit').

Runs the selection of selection.py (--quick: the lighting tests and a
sample; default: all of it) on surfaceless EGL, once with Mesa alone and
once with LD_PRELOAD=liblitgl.so, in parallel, each with a timeout (a hang
is a failure).  Mesa's results are cached by piglit and Mesa version in
--cache.  A test that passes on Mesa and not under litgl is a regression;
so is a lighting test litgl did not light (LITGL_STATS lit_vertices = 0).
Writes results.json and report.html into --out; exits 1 when there is a
regression, 0 otherwise.

Python 3 standard library only.
"""

import argparse
import concurrent.futures
import hashlib
import html
import json
import os
import re
import signal
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import selection  # noqa: E402

DEFAULT_BIN = "/usr/lib/x86_64-linux-gnu/piglit/bin"
STATS_RE = re.compile(r"litgl stats: lit_vertices=(\d+) lit_draws=(\d+) forwarded_draws=(\d+)")

# piglit's order of results, best first (framework/status.py); a test's
# result is its worst subtest's, as piglit's summary has it.
RANK = {"notrun": -2, "skip": -1, "pass": 0, "warn": 10, "fail": 30, "timeout": 50, "crash": 60}
FIRST_LINES = 12


def package_version(pkg):
    try:
        p = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True, text=True)
        return p.stdout.strip() if p.returncode == 0 else None
    except OSError:
        return None


def file_digest(path):
    h = hashlib.sha1()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()[:12]


def versions(bin_dir):
    """(piglit version, Mesa version): the packages', or digests of the
    files when dpkg does not know them."""
    piglit = package_version("piglit") or file_digest(os.path.join(bin_dir, "shader_runner"))
    mesa = package_version("libegl-mesa0") or package_version("libgl1-mesa-dri") or "unknown"
    return piglit, mesa


def piglit_result(rc, out, timed_out):
    """(result, subtests) from a piglit test's exit status and stdout, the
    way piglit's framework reads them."""
    result, subtests = None, {}
    for line in out.splitlines():
        if not line.startswith("PIGLIT:"):
            continue
        try:
            d = json.loads(line[8:])
        except ValueError:
            continue
        if "result" in d:
            result = d["result"]
        elif "subtest" in d:
            subtests.update(d["subtest"])
        elif "enumerate subtests" in d:
            for n in d["enumerate subtests"]:
                subtests.setdefault(n, "notrun")
    if timed_out:
        return "timeout", subtests
    if rc < 0:  # killed by a signal
        return "crash", subtests
    if subtests:
        result = max(subtests.values(), key=lambda r: RANK.get(r, RANK["fail"]))
    if rc != 0:
        result = "warn" if result == "pass" else "fail"
    return result or "fail", subtests


def run_one(test, bin_dir, env, timeout):
    argv = [os.path.join(bin_dir, test.command[0])] + test.command[1:] + ["-auto", "-fbo"]
    started = time.time()
    timed_out = False
    try:
        p = subprocess.Popen(argv, cwd=os.path.dirname(bin_dir), env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.PIPE, text=True, errors="replace",
                             start_new_session=True)
    except OSError as e:
        return {"result": "fail", "subtests": {}, "rc": None, "out": "", "err": str(e),
                "seconds": 0.0, "command": argv}
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        timed_out = True
        os.killpg(p.pid, signal.SIGKILL)
        out, err = p.communicate()
    result, subtests = piglit_result(p.returncode, out, timed_out)
    r = {"result": result, "subtests": subtests, "rc": p.returncode, "seconds": round(time.time() - started, 2),
         "timeout": timeout,
         "out": out[-20000:], "err": err[-20000:], "command": argv}
    m = STATS_RE.findall(err)
    if m:
        r["lit_vertices"], r["lit_draws"], r["forwarded_draws"] = (int(x) for x in m[-1])
    return r


def base_env():
    env = dict(os.environ)
    for k in list(env):
        if k.startswith("LITGL_") or k in ("LD_PRELOAD", "LD_LIBRARY_PATH"):
            del env[k]
    env["PIGLIT_PLATFORM"] = "surfaceless_egl"
    # llvmpipe's own threads: one each, since we run tests side by side.
    env.setdefault("LP_NUM_THREADS", "1")
    return env


def run_all(tests, bin_dir, env, timeout, jobs, label):
    results = {}
    done = 0
    with concurrent.futures.ThreadPoolExecutor(max_workers=jobs) as pool:
        futures = {pool.submit(run_one, t, bin_dir, env, timeout): t for t in tests}
        for f in concurrent.futures.as_completed(futures):
            t = futures[f]
            results[t.name] = f.result()
            done += 1
            if results[t.name]["result"] not in ("pass", "skip"):
                print(f"[{label} {done}/{len(tests)}] {results[t.name]['result']}: {t.name}", flush=True)
    return results


def first_failure_lines(r):
    """The lines that say what went wrong: the test's own output less the
    PIGLIT: result lines and litgl's statistics."""
    lines = [l for l in (r.get("out", "") + "\n" + r.get("err", "")).splitlines()
             if l.strip() and not l.startswith("PIGLIT:") and not STATS_RE.search(l)]
    if r["result"] == "timeout":
        lines.insert(0, "(killed: no result within the timeout)")
    if r["result"] == "crash":
        lines.insert(0, f"(crashed: exit status {r['rc']})")
    return lines[:FIRST_LINES]


def compare(tests, mesa, litgl):
    """The regressions: (test, why) for every test passing on Mesa and not
    under litgl, and every lighting test litgl did not light."""
    regressions = []
    for t in tests:
        m, l = mesa[t.name], litgl[t.name]
        if m["result"] == "pass" and l["result"] != "pass":
            lost = sorted(n for n, v in m["subtests"].items()
                          if v == "pass" and l["subtests"].get(n) != "pass")
            regressions.append((t, l["result"] + (f" ({len(lost)} subtests)" if lost else ""), lost))
        elif m["result"] != "pass":
            lost = sorted(n for n, v in m["subtests"].items()
                          if v == "pass" and l["subtests"].get(n) not in ("pass", None))
            if lost:
                regressions.append((t, f"{len(lost)} subtests", lost))
        if selection.is_lighting(t.name) and l["result"] != "skip" and not l.get("lit_vertices"):
            regressions.append((t, "not lit by litgl (lit_vertices=%s)" % l.get("lit_vertices"), []))
    return regressions


def counts(results):
    c = {}
    for r in results.values():
        c[r["result"]] = c.get(r["result"], 0) + 1
    return c


def write_report(path, meta, tests, mesa, litgl, regressions):
    e = html.escape
    rows = []
    for t, why, lost in regressions:
        l = litgl[t.name]
        detail = "\n".join(first_failure_lines(l))
        if lost:
            detail = "subtests: " + ", ".join(lost) + "\n" + detail
        rows.append(f"<tr><td>{e(t.name)}</td><td>{e(mesa[t.name]['result'])}</td><td>{e(why)}</td>"
                    f"<td><pre>{e(' '.join(l['command']))}\n{e(detail)}</pre></td></tr>")
    lit_rows = "".join(
        f"<tr><td>{e(t.name)}</td><td>{e(litgl[t.name]['result'])}</td>"
        f"<td>{litgl[t.name].get('lit_vertices', '-')}</td></tr>"
        for t in tests if selection.is_lighting(t.name))
    all_rows = "".join(
        f"<tr><td>{e(t.name)}</td><td>{e(mesa[t.name]['result'])}</td><td>{e(litgl[t.name]['result'])}</td>"
        f"<td>{litgl[t.name].get('lit_vertices', '-')}</td><td>{litgl[t.name]['seconds']}</td></tr>"
        for t in tests)
    body = f"""<!doctype html><meta charset="utf-8"><title>litgl piglit report</title>
<style>body{{font-family:sans-serif}} td{{vertical-align:top;border-bottom:1px solid #ccc;padding:2px 6px}}
pre{{margin:0;white-space:pre-wrap}}</style>
<h1>litgl under piglit</h1>
<p>{e(meta['mode'])} selection: {len(tests)} tests; piglit {e(meta['piglit'])}, Mesa {e(meta['mesa'])};
timeout {meta['timeout']} s; {e(meta['date'])}</p>
<p>Mesa: {e(json.dumps(counts(mesa)))}<br>litgl: {e(json.dumps(counts(litgl)))}</p>
<h2>Passing on Mesa, not under litgl (or not lit): {len({t.name for t, _, _ in regressions})} tests</h2>
<table><tr><th>test</th><th>Mesa</th><th>litgl</th><th>command and first failure lines</th></tr>
{''.join(rows)}</table>
<h2>Lighting tests</h2><table><tr><th>test</th><th>litgl</th><th>lit vertices</th></tr>{lit_rows}</table>
<h2>Every test</h2><table><tr><th>test</th><th>Mesa</th><th>litgl</th><th>lit vertices</th><th>s</th></tr>
{all_rows}</table>
"""
    with open(path, "w") as f:
        f.write(body)


def mesa_results(tests, args, env, piglit_v, mesa_v):
    """Mesa's results, from the cache where it has them (same piglit, same
    Mesa, same command)."""
    os.makedirs(args.cache, exist_ok=True)
    profile = os.path.basename(args.profile).split(".")[0]
    safe = re.sub(r"[^A-Za-z0-9.+-]", "_", f"mesa-{piglit_v}-{mesa_v}-{profile}")
    cache_path = os.path.join(args.cache, safe + ".json")
    cache = {}
    if os.path.exists(cache_path) and not args.fresh:
        with open(cache_path) as f:
            cache = json.load(f)
    def stale(t):
        r = cache.get(t.name)
        # A timeout is run again with a longer timeout.
        return (r is None or r["command"][1:-2] != t.command[1:]
                or (r["result"] == "timeout" and r.get("timeout", 0) < args.timeout))

    to_run = [t for t in tests if stale(t)]
    print(f"Mesa: {len(tests) - len(to_run)} cached ({cache_path}), {len(to_run)} to run", flush=True)
    fresh = run_all(to_run, args.bin, env, args.timeout, args.jobs, "mesa")
    cache.update(fresh)
    if fresh:
        tmp = cache_path + ".tmp"
        with open(tmp, "w") as f:
            json.dump(cache, f)
        os.replace(tmp, cache_path)
    return {t.name: cache[t.name] for t in tests}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True, help="liblitgl.so")
    ap.add_argument("--quick", action="store_true", help="the quick selection")
    ap.add_argument("--profile", default=selection.DEFAULT_PROFILE)
    ap.add_argument("--bin", default=DEFAULT_BIN)
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 2)
    ap.add_argument("--timeout", type=float, default=300, help="seconds per test run (a hang is a failure)")
    ap.add_argument("--cache", default=os.path.expanduser("~/.cache/litgl/piglit"))
    ap.add_argument("--fresh", action="store_true", help="run Mesa again, ignoring the cache")
    ap.add_argument("--filter", help="only tests whose name matches this regular expression")
    ap.add_argument("--whole-profile", action="store_true",
                    help="every test of --profile instead of the selection (e.g. quick_gl.xml.gz)")
    ap.add_argument("--sample", type=int, default=1, metavar="N", help="every N-th test only")
    ap.add_argument("--out", required=True, help="folder for results.json and report.html")
    a = ap.parse_args()

    if not os.path.isdir(a.bin) or not os.path.exists(a.profile):
        print(f"piglit is not installed ({a.bin}, {a.profile}): apt-get install piglit "
              f"(tools/dev setup installs debian-packages.txt)", file=sys.stderr)
        return 1
    profile = selection.load_profile(a.profile)
    if a.whole_profile:
        tests = profile
    else:
        tests = selection.quick_selection(profile) if a.quick else selection.full_selection(profile)
    if a.filter:
        tests = [t for t in tests if re.search(a.filter, t.name)]
    tests = tests[::max(a.sample, 1)]
    piglit_v, mesa_v = versions(a.bin)
    mode = "whole profile" if a.whole_profile else "quick" if a.quick else "full"
    print(f"{mode} selection ({os.path.basename(a.profile)}, every {a.sample}): {len(tests)} tests; piglit {piglit_v}, Mesa {mesa_v}; "
          f"{a.jobs} jobs, timeout {a.timeout:g} s", flush=True)
    started = time.time()
    env = base_env()
    mesa = mesa_results(tests, a, env, piglit_v, mesa_v)
    lit_env = dict(env, LD_PRELOAD=os.path.abspath(a.lib), LITGL_STATS="1")
    litgl = run_all(tests, a.bin, lit_env, a.timeout, a.jobs, "litgl")
    regressions = compare(tests, mesa, litgl)

    os.makedirs(a.out, exist_ok=True)
    meta = {"mode": f"{mode} ({os.path.basename(a.profile)}, every {a.sample})", "piglit": piglit_v, "mesa": mesa_v, "timeout": a.timeout,
            "date": time.strftime("%Y-%m-%d %H:%M:%S UTC", time.gmtime())}
    with open(os.path.join(a.out, "results.json"), "w") as f:
        json.dump({"meta": meta, "mesa": mesa, "litgl": litgl,
                   "regressions": [[t.name, why, lost] for t, why, lost in regressions]}, f, indent=1)
    report = os.path.join(a.out, "report.html")
    write_report(report, meta, tests, mesa, litgl, regressions)

    mesa_pass = sum(1 for t in tests if mesa[t.name]["result"] == "pass")
    print(f"\nMesa: {counts(mesa)}\nlitgl: {counts(litgl)}")
    for t, why, lost in regressions:
        print(f"REGRESSION {t.name}: {why}")
        for line in first_failure_lines(litgl[t.name])[:4]:
            print("    " + line)
    failing = len({t.name for t, _, _ in regressions})
    print(f"{len(tests)} tests, {mesa_pass} pass on Mesa, {failing} regress under litgl "
          f"({time.time() - started:.0f} s); report: {report}")
    return 1 if regressions else 0


if __name__ == "__main__":
    sys.exit(main())
