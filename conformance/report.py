"""report.py: the conformance report (HTML with its PNGs, and a text summary)
for conformance/run.  Python 3 standard library only."""
import html
import os

TOL = 2.0  # levels; conformance/run may lower it (--tolerance)

# CF_DEP_* of conformance/conf.h, in bit order.
DEP_BITS = ["shininess0-attenuation / shininess0-spot", "spot-cutoff-equality",
            "color-material-back-only", "pow-0-0-two-sided (llvmpipe)", "color-material-enable-keeps-material",
            "specular-beyond-float", "-", "-"]


def agg(stats_list):
    out = {"max": 0.0, "sum": 0.0, "count": 0, "within1": 0, "excluded": 0, "departure": 0, "cases": 0}
    for s in stats_list:
        out["max"] = max(out["max"], s["max"])
        for k in ("sum", "count", "within1", "excluded", "departure"):
            out[k] += s[k]
        out["cases"] += 1
    return out


def mean(s):
    return s["sum"] / s["count"] if s["count"] else 0.0


def within(s):
    return 100.0 * s["within1"] / s["count"] if s["count"] else 100.0


def summary_rows(r):
    """(check, cases, compared, max, mean, within1 %, excluded, verdict, threshold?) per row."""
    rows = []
    sw = r["sweep"]

    backends = r.get("backends", ["llvmpipe", "softpipe"])

    def sweep_row(label, driver, key, thresholded=True):
        if driver not in backends:  # not run (--backends): no row
            return
        cases = [d[key] for d in sw[driver] if key in d]
        a = agg(cases)
        ok = a["max"] <= TOL if thresholded else None
        rows.append((label, a["cases"], a["count"], a["max"], mean(a), within(a),
                     "%d (%d departures)" % (a["excluded"], a["departure"]), ok))

    sweep_row("sweep: litgl vs Mesa llvmpipe", "llvmpipe", "litgl_vs_mesa")
    sweep_row("sweep: litgl vs Mesa softpipe", "softpipe", "litgl_vs_mesa")
    sweep_row("sweep: litgl vs litgl double reference", "llvmpipe", "litgl_vs_reference")
    sweep_row("sweep: litgl vs truth evaluator", "llvmpipe", "litgl_vs_truth")
    sweep_row("sweep: litgl double vs truth evaluator", "llvmpipe", "double_vs_truth")
    sweep_row("sweep: colour sum (separate specular), vs llvmpipe", "llvmpipe", "colorsum_vs_mesa")
    sweep_row("sweep: colour sum (separate specular), vs softpipe", "softpipe", "colorsum_vs_mesa")
    sweep_row("sweep: colour sum (separate specular), vs truth", "llvmpipe", "colorsum_vs_truth")
    sweep_row("sweep: Mesa llvmpipe vs truth (all, for the record)", "llvmpipe", "mesa_vs_truth", False)
    sweep_row("sweep: Mesa softpipe vs truth (all, for the record)", "softpipe", "mesa_vs_truth", False)
    for driver in backends:
        a = agg([by[driver]["litgl_vs_mesa"] for by in r["scenes"].values() if driver in by])
        rows.append(("scenes: litgl vs Mesa %s (per vertex)" % driver, a["cases"], a["count"], a["max"], mean(a),
                     within(a), "0", a["max"] <= TOL))
    a = agg([by["llvmpipe"]["litgl_vs_reference"] for by in r["scenes"].values() if "llvmpipe" in by])
    rows.append(("scenes: litgl vs litgl double reference (per vertex)", a["cases"], a["count"], a["max"], mean(a),
                 within(a), "0", a["max"] <= TOL))
    for key, label in (("litgl_vs_llvmpipe", "images: litgl vs Mesa llvmpipe (pixels)"),
                       ("litgl_vs_softpipe", "images: litgl vs Mesa softpipe (pixels)")):
        ims = [v[key] for v in r["images"].values() if key in v]
        if ims:
            cov = sum(i["covered"] for i in ims)
            mx = max(i["max"] for i in ims)
            mn = sum(i["mean"] * i["covered"] for i in ims) / max(cov, 1)
            w1 = 100.0 * sum(i["within1"] for i in ims) / max(cov, 1)
            rows.append((label, len(ims), cov, float(mx), mn, w1, "0", None))
    ex = [by["llvmpipe"] for by in r["extremes"].values() if "llvmpipe" in by]
    nf = sum(sum(d[p]["gl_nonfinite"] + d[p]["core_nonfinite"] for p in ("float", "double")) for d in ex)
    right = sum(1 for d in ex if d["right"])
    known = sum(1 for d in ex if not d["right"] and d.get("known_bug"))
    worst = max([max(d[p][k] for p in ("float", "double") for k in ("gl_max", "core_max")) for d in ex] or [0])
    rows.append(("extremes: rows right in float and double", len(ex), right, worst, 0.0, 100.0 * right / max(len(ex), 1),
                 "NaN/Inf outputs: %d; known litgl bugs: %d" % (nf, known), right + known == len(ex) and nf == 0))
    dep = [by for by in r["departures"].values()]
    lr = sum(1 for by in dep if all(d["litgl_right"] for d in by.values()))
    inh = sum(1 for by in dep if not all(d["litgl_right"] for d in by.values())
              and all(d["litgl_right"] or d.get("inherited") for d in by.values()))
    rows.append(("departures: litgl gives the specification's answer", len(dep), lr, 0.0, 0.0,
                 100.0 * lr / max(len(dep), 1),
                 "Mesa departs: llvmpipe %d, softpipe %d; in Mesa's rasterization, inherited by litgl: %d" % (
                     sum(1 for by in dep if by.get("llvmpipe", {}).get("mesa_departs")),
                     sum(1 for by in dep if by.get("softpipe", {}).get("mesa_departs")), inh),
                 lr + inh == len(dep)))
    return rows


def oracle_rows(r):
    rows = []
    for sid in r["scene_order"]:
        im = r["images"].get(sid, {})
        if "litgl_vs_oracle" in im and "llvmpipe_vs_oracle" in im:
            a, b = im["litgl_vs_oracle"], im["llvmpipe_vs_oracle"]
            rows.append((sid, a["covered"], a["max"], a["mean"], 100.0 * a["within2"] / max(a["covered"], 1),
                         b["max"], b["mean"], 100.0 * b["within2"] / max(b["covered"], 1)))
    return rows


def text_summary(r):
    lines = ["litgl conformance (%s mode, sweep seeds %d-%d, %.0f s)" % (r["mode"], r["seeds"][0], r["seeds"][1],
                                                                     r["seconds"])]
    hdr = "%-56s %6s %9s %8s %8s %9s  %s" % ("check", "cases", "values", "max", "mean", "within1", "verdict")
    lines += [hdr, "-" * len(hdr)]
    for label, cases, count, mx, mn, w1, excl, ok in summary_rows(r):
        verdict = "ok" if ok else ("info" if ok is None else "FAIL")
        lines.append("%-56s %6d %9d %8.3f %8.4f %8.2f%%  %s  [%s]" % (label, cases, count, mx, mn, w1, verdict, excl))
    lines.append("")
    lines.append("per-pixel oracle (Phong) distance, 8-bit levels over covered pixels:")
    lines.append("%-12s %8s | %-28s | %-28s" % ("scene", "pixels", "litgl: max / mean / <=2", "Mesa llvmpipe: max / mean / <=2"))
    for sid, cov, a_max, a_mean, a_w2, b_max, b_mean, b_w2 in oracle_rows(r):
        lines.append("%-12s %8d | %4d / %7.3f / %6.2f%%      | %4d / %7.3f / %6.2f%%" % (
            sid, cov, a_max, a_mean, a_w2, b_max, b_mean, b_w2))
    return "\n".join(lines)


CSS = """
body{font-family:system-ui,sans-serif;margin:24px;color:#222;max-width:1500px}
h1{font-size:22px}h2{font-size:18px;margin-top:32px;border-bottom:1px solid #ccc}
table{border-collapse:collapse;margin:8px 0;font-size:13px}
td,th{border:1px solid #ccc;padding:3px 7px;text-align:left;vertical-align:top}
th{background:#f0f0f0}td.n{text-align:right;font-variant-numeric:tabular-nums}
.ok{color:#080;font-weight:bold}.fail{color:#c00;font-weight:bold}.info{color:#666}
.sw{display:inline-block;width:14px;height:14px;border:1px solid #888;vertical-align:middle;margin-right:4px}
.imgs{display:flex;flex-wrap:wrap;gap:8px}.imgs figure{margin:0}.imgs img{width:240px;border:1px solid #ccc}
figcaption{font-size:12px;color:#444}pre{background:#f7f7f7;padding:8px;font-size:11px;overflow:auto;max-height:400px}
"""


def esc(s):
    return html.escape(str(s))


def verdict_cell(ok):
    if ok is None:
        return '<td class="info">info</td>'
    return '<td class="ok">ok</td>' if ok else '<td class="fail">FAIL</td>'


def swatch(c):
    if c is None:
        return "-"
    if any(x != x for x in c):  # NaN
        return "lost"
    rgb = tuple(int(max(0, min(1, x)) * 255 + 0.5) for x in c[:3])
    return '<span class="sw" style="background:rgb(%d,%d,%d)"></span>%.3f %.3f %.3f %.3f' % (rgb + tuple(c))


def feature_rows(r):
    feats = {}
    for driver in ("llvmpipe", "softpipe"):
        for d in r["sweep"][driver]:
            for f in sorted(set(d["features"].split(","))):
                e = feats.setdefault(f, {"llvmpipe": [], "softpipe": [], "ref": [], "truth": [], "mesa_truth": []})
                e[driver].append(d["litgl_vs_mesa"])
                if driver == "llvmpipe":
                    e["ref"].append(d["litgl_vs_reference"])
                    e["truth"].append(d["litgl_vs_truth"])
                    e["mesa_truth"].append(d["mesa_vs_truth"])
    return feats


def write(out, r):
    p = []
    p.append("<!doctype html><html><head><meta charset='utf-8'><title>litgl conformance</title>")
    p.append("<style>%s</style></head><body>" % CSS)
    fails = r["failures"]
    p.append("<h1>litgl conformance report</h1>")
    p.append("<p>%s mode; sweep seeds %d&ndash;%d; %.0f s. Verdict: %s</p>" % (
        esc(r["mode"]), r["seeds"][0], r["seeds"][1], r["seconds"],
        '<span class="ok">all thresholds met</span>' if not fails else
        '<span class="fail">%d threshold failure(s)</span>' % len(fails)))
    p.append("<p>Errors are in 8-bit levels (1 level = 1/255). Thresholds: per-vertex within 2 levels of Mesa "
             "outside the named departures (and of litgl's double reference and the truth evaluator); 0 NaN/Inf; "
             "every extremes row right in float and double. The truth evaluator (conformance/truth.c) is written "
             "from lighting.md and shares no code with src/light; vertices within 1e-4 of a discontinuity of the "
             "equation (a cone edge, n&middot;L = 0 where specular switches on, cancelling terms beyond float "
             "range) are ill-conditioned and left out, counted under <i>excluded</i>.</p>")
    if fails:
        p.append("<h2>Failures</h2><ul>%s</ul>" % "".join("<li>%s</li>" % esc(f) for f in fails[:200]))

    p.append("<h2>Summary</h2><table><tr><th>check</th><th>cases</th><th>values</th><th>max</th><th>mean</th>"
             "<th>within 1 level</th><th>excluded / notes</th><th>verdict</th></tr>")
    for label, cases, count, mx, mn, w1, excl, ok in summary_rows(r):
        p.append("<tr><td>%s</td><td class=n>%d</td><td class=n>%d</td><td class=n>%.3f</td><td class=n>%.4f</td>"
                 "<td class=n>%.2f%%</td><td>%s</td>%s</tr>" % (esc(label), cases, count, mx, mn, w1, esc(excl),
                                                                verdict_cell(ok)))
    p.append("</table>")

    p.append("<h2>Per-pixel oracle distance</h2><p>The oracle (conformance/oracle.c) draws each scene through "
             "OSMesa alone with a GLSL program that interpolates the normal, renormalizes it per pixel and "
             "evaluates lighting.md there (Phong shading). The distance below is how far per-vertex lighting "
             "(Gouraud: litgl and Mesa alike) is from it, over the pixels the scene covers: the number "
             "per-fragment work must shrink.</p>")
    p.append("<table><tr><th>scene</th><th>pixels</th><th>litgl max</th><th>litgl mean</th><th>litgl &le;2</th>"
             "<th>Mesa llvmpipe max</th><th>Mesa mean</th><th>Mesa &le;2</th></tr>")
    for sid, cov, a_max, a_mean, a_w2, b_max, b_mean, b_w2 in oracle_rows(r):
        p.append("<tr><td>%s</td><td class=n>%d</td><td class=n>%d</td><td class=n>%.3f</td><td class=n>%.2f%%</td>"
                 "<td class=n>%d</td><td class=n>%.3f</td><td class=n>%.2f%%</td></tr>" % (
                     esc(sid), cov, a_max, a_mean, a_w2, b_max, b_mean, b_w2))
    p.append("</table>")

    p.append("<h2>Per-feature breakdown (state sweep)</h2><p>Each case carries the features it uses; a row "
             "aggregates every case with that feature, so a regression points at its feature. Per-vertex max / "
             "mean / fraction within one level.</p>")
    p.append("<table><tr><th>feature</th><th>cases</th><th>vs llvmpipe</th><th>vs softpipe</th>"
             "<th>vs double reference</th><th>vs truth</th><th>Mesa llvmpipe vs truth (all)</th></tr>")
    for f, e in sorted(feature_rows(r).items()):
        cells = []
        for k in ("llvmpipe", "softpipe", "ref", "truth", "mesa_truth"):
            a = agg(e[k])
            bad = k != "mesa_truth" and a["max"] > TOL
            cells.append('<td class=n%s>%.2f / %.3f / %.1f%%</td>' % (' style="color:#c00"' if bad else "",
                                                                     a["max"], mean(a), within(a)))
        p.append("<tr><td>%s</td><td class=n>%d</td>%s</tr>" % (esc(f), len(e["llvmpipe"]), "".join(cells)))
    p.append("</table>")

    p.append("<h2>Mesa's departures from the specification</h2><p>Each entry: the specification's answer (the "
             "truth evaluator), each Mesa driver's, litgl's in float and double precision, and a minimal "
             "reproducer that links OSMesa alone (built and run under both drivers by this report; its output is "
             "shown). These vertices are left out of the Mesa threshold in the sweep.</p>")
    p.append("<table><tr><th>departure</th><th>specification</th><th>Mesa llvmpipe</th><th>Mesa softpipe</th>"
             "<th>litgl float</th><th>litgl double</th><th>test</th></tr>")
    for did, by in r["departures"].items():
        d, s = by.get("llvmpipe"), by.get("softpipe", {})
        if not d:
            continue
        ok = all(x["litgl_right"] for x in by.values())
        if not ok and all(x["litgl_right"] or x.get("inherited") for x in by.values()):
            ok = None  # Mesa's rasterization: litgl inherits the answer
        if d.get("api"):
            cols = [esc(d["truth_text"]), esc(d["mesa_text"]), esc(s.get("mesa_text", "-")), esc(d["litgl_text"]),
                    esc(d["litgl_text"])]
        else:
            cols = [swatch(d["truth"]), swatch(d["mesa"]) + (" <b>departs</b>" if d["mesa_departs"] else ""),
                    (swatch(s["mesa"]) + (" <b>departs</b>" if s["mesa_departs"] else "")) if s else "-",
                    swatch(d["litgl_float"]), swatch(d["litgl_double"])]
        runs = d.get("repro_runs", {})
        runtxt = "".join("\n/* %s:\n%s\n*/" % (k, v) for k, v in runs.items())
        p.append("<tr><td><b>%s</b><br>%s<br><i>spec:</i> %s<br><i>found by:</i> %s"
                 "<details><summary>reproducer</summary><pre>%s%s</pre></details></td>%s%s</tr>" % (
                     esc(did), esc(d["title"]), esc(d["spec"]), esc(d["found"]), esc(d["repro"]), esc(runtxt),
                     "".join("<td>%s</td>" % c for c in cols), verdict_cell(ok)))
    p.append("</table>")

    p.append("<h3>What the departures left out of the sweep's Mesa comparison</h3><p>Per departure: the "
             "vertex colours its predicate excluded, and how many of those litgl and Mesa really disagree on by "
             "more than 2 levels (litgl being right there: it is checked against the truth on every vertex). A "
             "vertex can carry several departures.</p><table><tr><th>departure (predicate)</th>"
             "<th>llvmpipe: excluded</th><th>differ &gt; 2</th><th>softpipe: excluded</th><th>differ &gt; 2</th></tr>")
    for bit, name in enumerate(DEP_BITS):
        if name == "-":
            continue
        cells = []
        for driver in ("llvmpipe", "softpipe"):
            ex = sum(d["litgl_vs_mesa"].get("dep_excluded", [0] * 8)[bit] for d in r["sweep"][driver])
            df = sum(d["litgl_vs_mesa"].get("dep_differs", [0] * 8)[bit] for d in r["sweep"][driver])
            cells.append("<td class=n>%d</td><td class=n>%d</td>" % (ex, df))
        p.append("<tr><td>%s</td>%s</tr>" % (esc(name), "".join(cells)))
    p.append("</table>")

    p.append("<h2>The extremes suite</h2><p>Each row through GL (feedback) and through the light core "
             "(lgl_light_batch) in float and double, against the truth evaluator: the largest error in levels "
             "and the NaN/Inf outputs. <i>points</i>: how many of the row's points the clipper let through "
             "(NaN positions are dropped; the core path checks every one). Mesa's error is for the record.</p>")
    p.append("<table><tr><th>row</th><th>policy (lighting.md)</th><th>float gl / core</th><th>double gl / core</th>"
             "<th>NaN/Inf</th><th>points</th><th>validation</th><th>Mesa llvmpipe</th><th>Mesa softpipe</th>"
             "<th>verdict</th></tr>")
    for i, by in sorted(r["extremes"].items()):
        d, s = by.get("llvmpipe"), by.get("softpipe")
        if not d:
            continue
        nf = sum(d[q]["gl_nonfinite"] + d[q]["core_nonfinite"] for q in ("float", "double"))
        p.append("<tr><td>%s</td><td>%s</td><td class=n>%.2f / %.2f</td><td class=n>%.2f / %.2f</td>"
                 "<td class=n>%d</td><td class=n>%d/%d</td><td>%s</td><td class=n>%.1f</td><td class=n>%s</td>%s</tr>" % (
                     esc(d["name"]), esc(d["policy"]), d["float"]["gl_max"], d["float"]["core_max"],
                     d["double"]["gl_max"], d["double"]["core_max"], nf, d["float"]["gl_points"], d["points"],
                     "rejected" if d["float"]["rejected"] else "-", d["mesa"]["gl_max"],
                     "%.1f" % s["mesa"]["gl_max"] if s else "-",
                     verdict_cell(d["right"]) if d["right"] or not d.get("known_bug") else
                     '<td class="fail">known litgl bug: %s</td>' % esc(d["known_bug"])))
    p.append("</table>")

    p.append("<h2>Image scenes</h2><p>Mesa's picture (its own lighting), litgl's, their difference "
             "(&times;64), the per-pixel oracle and litgl's distance from it (&times;8). Per-vertex numbers are "
             "from GL_FEEDBACK of the whole scene.</p>")
    for sid in r["scene_order"]:
        by = r["scenes"].get(sid, {})
        im = r["images"].get(sid, {})
        p.append("<h3>%s</h3><table><tr><th>per vertex</th><th>values</th><th>max</th><th>mean</th>"
                 "<th>within 1</th></tr>" % esc(sid))
        for driver, d in sorted(by.items()):
            for key, label in (("litgl_vs_mesa", "litgl vs Mesa " + driver), ("litgl_vs_reference",
                                                                               "litgl vs double reference")):
                if key == "litgl_vs_reference" and driver != "llvmpipe":
                    continue
                s = d[key]
                p.append("<tr><td>%s</td><td class=n>%d</td><td class=n>%.3f</td><td class=n>%.4f</td>"
                         "<td class=n>%.2f%%</td></tr>" % (esc(label), s["count"], s["max"], mean(s), within(s)))
        for key, v in sorted(im.items()):
            p.append("<tr><td>image %s</td><td class=n>%d px</td><td class=n>%d</td><td class=n>%.4f</td>"
                     "<td class=n>%.2f%%</td></tr>" % (esc(key.replace("_", " ")), v["covered"], v["max"], v["mean"],
                                                       100.0 * v["within1"] / max(v["covered"], 1)))
        p.append("</table><div class=imgs>")
        for f, cap in (("mesa-llvmpipe.png", "Mesa llvmpipe"), ("litgl.png", "litgl"),
                       ("diff-litgl-llvmpipe.png", "|litgl - llvmpipe| x64"), ("mesa-softpipe.png", "Mesa softpipe"),
                       ("diff-litgl-softpipe.png", "|litgl - softpipe| x64"), ("oracle.png", "per-pixel oracle"),
                       ("diff-litgl-oracle.png", "|litgl - oracle| x8")):
            rel = "img/%s/%s" % (sid, f)
            if os.path.exists(os.path.join(out, rel)):
                p.append("<figure><img src='%s' alt='%s'><figcaption>%s</figcaption></figure>" % (rel, esc(cap), esc(cap)))
        p.append("</div>")
    if r.get("timings"):
        p.append("<h2>Where the time went</h2><p>Per phase: its processes, their summed wall and CPU time, and "
                 "the span from the first start to the last end (%d processes at a time).</p>" % r.get("jobs", 0))
        p.append("<table><tr><th>phase</th><th>processes</th><th>wall, summed</th><th>CPU</th><th>span</th></tr>")
        for t in r["timings"]:
            p.append("<tr><td>%s</td><td class=n>%d</td><td class=n>%.1f s</td><td class=n>%.1f s</td>"
                     "<td class=n>%.1f s</td></tr>" % (esc(t["phase"]), t["tasks"], t["wall"], t["cpu"], t["span"]))
        p.append("</table>")
    p.append("</body></html>")
    path = os.path.join(out, "index.html")
    with open(path, "w") as f:
        f.write("\n".join(p))
    return path


def timing_text(r):
    """Where the run's time went: a row a phase."""
    rows = r.get("timings", [])
    lines = ["%-28s %6s %10s %10s %10s" % ("phase", "procs", "wall sum", "cpu sum", "span")]
    for p in rows:
        lines.append("%-28s %6d %9.1fs %9.1fs %9.1fs" % (p["phase"], p["tasks"], p["wall"], p["cpu"], p["span"]))
    lines.append("%-28s %6s %10s %9.1fs %9.1fs" % ("total", "", "", sum(p["cpu"] for p in rows), r["seconds"]))
    return "\n".join(lines)
