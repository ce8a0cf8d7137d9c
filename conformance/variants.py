"""Image rows for litgl's modes beyond Mesa parity (conformance/run).

Each row draws one scene through litgl in a mode Mesa does not have --
Phong's specular model (LITGL_SPECULAR, issue 11 item 3), adaptive shading
(LITGL_SHADING, issue 11 items 2 and 4) -- and compares the picture with
the per-pixel oracle (conformance/oracle.c) drawn in the same specular
model, against the row's thresholds, in 8-bit levels over the covered
pixels: mean, share within 2 levels, max.  The per-vertex checks of
`litgl-conform scene` (litgl against its double reference) apply as to
every scene.

A row whose litgl mode this build does not have (litgl-conform scene
exits 3: "no such control") is reported as skipped, not as passed.  A row
in KNOWN misses its thresholds for a reason on record: it is shown, with
the note, and not counted (as extremes.c's known_bug rows); once it meets
them the run says so, and the note is to be removed.
"""
import os

# id, scene kind, tessellation (0: the scene's own), litgl-conform scene
# arguments, oracle arguments, thresholds (mean <=, within2 % >=, max <=),
# in the quick run too.
ROWS = [
    # Phong at a tessellation where Gouraud interpolation is small: the row
    # checks that litgl's Phong and the oracle's are the same model (against
    # the Blinn oracle litgl's Phong sphere-64 is at mean 5.9, max 89).
    ("phong-sphere-64", "sphere", 64, ["--specular", "phong"], ["--specular", "phong"],
     (0.5, 95.0, 32), True),
]

# Adaptive shading at the default tolerance 2 (issue 11, "Done when").
for _kind, _tess in (("sphere", 4), ("sphere", 8), ("teapots", 14), ("bunny", 0)):
    _sid = "%s-%d" % (_kind, _tess) if _kind == "sphere" else _kind
    ROWS.append(("adaptive-" + _sid, _kind, _tess, ["--shading", "adaptive", "--tolerance", "2"], [],
                 (0.5, 99.0, 8), _kind != "teapots"))


# Rows that miss their thresholds today, with why.  None: adaptive-bunny
# (max 10) and adaptive-teapots (97.88% within 2, max 73) met them once
# small edges and triangles were tested at their pixel centres
# (src/refine/samples.c): 0.352 / 99.98% / 6 and 0.129 / 99.99% / 4,
# tests/refine/check_oracle.py, 2026-12-17.
KNOWN = {}


def rows(quick):
    return [r for r in ROWS if r[6] or not quick]


def tasks(Task, after_all, conform, oracle, out, quick, env):
    """The makers of every row (scene and oracle), each row's comparison
    following once both exist."""
    made = []
    for rid, kind, tess, scene_args, oracle_args, _, _ in rows(quick):
        d = os.path.join(out, "img", rid)
        os.makedirs(d, exist_ok=True)
        targs = ["--kind", kind] + (["--tess", str(tess)] if tess else [])
        w = 30 if kind == "teapots" else 8 if kind == "bunny" else 2
        makers = [Task("scene-%s-llvmpipe" % rid, [conform, "scene"] + targs + scene_args + ["--out", d], env, w),
                  Task("oracle-%s" % rid, [oracle] + targs + oracle_args + ["--out", os.path.join(d, "oracle.png")],
                       env, w / 3)]
        makers[0].optional = True  # exit 3: this build has no such mode (skipped)
        after_all(makers, lambda d=d, rid=rid: compare(Task, conform, d, rid))
        made += makers
    return made


def compare(Task, conform, d, rid):
    a, b = os.path.join(d, "oracle.png"), os.path.join(d, "litgl.png")
    if not (os.path.exists(a) and os.path.exists(b)):
        return []
    t = Task("compare-%s" % rid, [conform, "compare", a, b, os.path.join(d, "diff-litgl-oracle.png"), "--gain", "8"])
    t.sid, t.keys = rid, {(a, b): "litgl_vs_oracle"}
    return [t]


def results(r, tasks_run, quick):
    """(id, thresholds, compare line or None, skipped) per row."""
    skipped = {t.name[len("scene-"):-len("-llvmpipe")] for t in tasks_run
               if t.name.startswith("scene-") and t.rc == 3}
    return [(rid, th, r["images"].get(rid, {}).get("litgl_vs_oracle"), rid in skipped)
            for rid, _, _, _, _, th, _ in rows(quick)]


def failures(res):
    fails = []
    for rid, (mean, within2, mx), im, skipped in res:
        if skipped:
            continue
        if im is None:
            fails.append("variant %s: no image comparison" % rid)
            continue
        w2 = 100.0 * im["within2"] / max(im["covered"], 1)
        missed = im["mean"] > mean or w2 < within2 or im["max"] > mx
        if rid in KNOWN:
            print("note: variant %s: %s" % (rid, "known, not counted: " + KNOWN[rid] if missed else
                                            "meets its thresholds now: remove it from variants.KNOWN"))
            continue
        if missed:
            fails.append("variant %s vs the oracle: mean %.3f (<= %g), within 2 %.2f%% (>= %g%%), max %d (<= %d)" % (
                rid, im["mean"], mean, w2, within2, im["max"], mx))
    return fails


def text(res):
    lines = ["litgl modes beyond Mesa, against the per-pixel oracle (8-bit levels over covered pixels):",
             "%-22s %8s | %-30s | %-26s | %s" % ("row", "pixels", "max / mean / <=2", "threshold", "verdict")]
    for rid, (mean, within2, mx), im, skipped in res:
        th = "%d / %.2f / %.0f%%" % (mx, mean, within2)
        if skipped or im is None:
            lines.append("%-22s %8s | %-30s | %-26s | %s" % (rid, "-", "-", th, "skipped" if skipped else "FAIL"))
            continue
        w2 = 100.0 * im["within2"] / max(im["covered"], 1)
        ok = im["mean"] <= mean and w2 >= within2 and im["max"] <= mx
        verdict = "ok" if ok else "known" if rid in KNOWN else "FAIL"
        lines.append("%-22s %8d | %4d / %7.3f / %6.2f%%      | %-26s | %s" % (
            rid, im["covered"], im["max"], im["mean"], w2, th, verdict))
    return "\n".join(lines)


# ---- the Phong sweep: litgl-conform sweep --phong -------------------------
# The sweep's random cases with Phong's specular model: Mesa has none, so
# litgl (float, double) is compared with its double reference and with the
# truth evaluator (truth.c) only, per vertex, at the run's tolerance.

PHONG_KEYS = ("litgl_vs_reference", "litgl_vs_truth", "double_vs_truth", "colorsum_vs_truth")


def sweep_tasks(Task, conform, first, count, env):
    if count <= 0:
        return []
    return [Task("sweep-phong-llvmpipe", [conform, "sweep", "--phong", "--seed", str(first), "--count", str(count)],
                 env, weight=count * 0.08)]


def sweep_results(tasks_run):
    return [d for t in tasks_run if t.name == "sweep-phong-llvmpipe" for d in t.lines
            if d.get("kind") == "sweep-phong"]


def sweep_failures(cases, tol, expected):
    fails = []
    if expected and not cases:
        fails.append("no phong sweep results")
    for d in cases:
        msgs = ["%s max %.4f/255" % (k, d[k]["max"]) for k in PHONG_KEYS if k in d and d[k]["max"] > tol]
        if d["nonfinite"]:
            msgs.append("%d NaN/Inf colours from litgl" % d["nonfinite"])
        if d["unmatched"]:
            msgs.append("%d feedback vertices unmatched" % d["unmatched"])
        if d["spread"] > 0.5:
            msgs.append("litgl colours of one vertex disagree by %.2f" % d["spread"])
        if d["gl_error"]:
            msgs.append("GL error 0x%x" % d["gl_error"])
        for m in msgs:
            fails.append("phong sweep seed %d: %s -- reproduce: litgl-conform sweep --phong --seed %d" % (
                d["seed"], m, d["seed"]))
    return fails


def sweep_text(cases, tol):
    lines = ["phong sweep (litgl-conform sweep --phong, %d cases), per vertex in 8-bit levels:" % len(cases)]
    for k in PHONG_KEYS:
        st = [d[k] for d in cases if k in d]
        if not st:
            continue
        count = sum(s["count"] for s in st)
        mx = max(s["max"] for s in st)
        mean = sum(s["sum"] for s in st) / max(count, 1)
        lines.append("  %-20s cases %4d  values %7d  max %7.4f  mean %7.5f  %s" % (
            k, len(st), count, mx, mean, "ok" if mx <= tol else "FAIL"))
    return "\n".join(lines)
