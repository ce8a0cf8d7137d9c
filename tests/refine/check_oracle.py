#!/usr/bin/env python3
"""Adaptive shading against the per-pixel oracle (conformance/oracle.c).

check_oracle.py CONFORM ORACLE OUTDIR KIND TESS: renders the scene with
litgl-conform under LITGL_SHADING=adaptive (tolerance 2, the default) and
with the oracle, compares them with litgl-conform compare, and fails
unless mean <= 0.5 levels, >= 99% of the covered pixels within 2 levels
and max <= 8 (issue 11's bounds).  Vertex shading, drawn the same way, must
miss them (the scene is one where the bounds mean something).

check_oracle.py CONFORM ORACLE OUTDIR KIND TESS K N: the same for frame K
of the N-frame light orbit (litgl-bench's wobble measure); vertex shading
is then not required to miss (a frame where the bounds mean something is
chosen by the test's author, and the vertex figures are printed)."""
import json
import os
import subprocess
import sys

conform, oracle, out, kind, tess = sys.argv[1:6]
orbit = sys.argv[6:8]
targs = ["--kind", kind] + (["--tess", tess] if tess != "0" else [])
d = os.path.join(out, "%s-%s" % (kind, tess) + ("-orbit-%s-of-%s" % tuple(orbit) if orbit else ""))
os.makedirs(d, exist_ok=True)
oargs = ["--orbit", orbit[1], "--frame", orbit[0]] if orbit else []
subprocess.run([oracle] + targs + oargs + ["--out", os.path.join(d, "oracle.png")], check=True, stdout=subprocess.DEVNULL)
failed = False
for shading in ("vertex", "adaptive"):
    sd = os.path.join(d, shading)
    os.makedirs(sd, exist_ok=True)
    env = dict(os.environ, LITGL_SHADING=shading, LITGL_TOLERANCE="", LITGL_REFINE_BUDGET="")
    subprocess.run([conform, "scene"] + targs + (["--orbit"] + orbit if orbit else []) + ["--out", sd], check=True, env=env, stdout=subprocess.DEVNULL,
                   stderr=subprocess.DEVNULL)
    p = subprocess.run([conform, "compare", os.path.join(d, "oracle.png"), os.path.join(sd, "litgl.png"),
                        os.path.join(sd, "diff.png"), "--gain", "8"], check=True, capture_output=True, text=True)
    r = json.loads(p.stdout)
    within2 = r["within2"] / r["covered"]
    ok = r["mean"] <= 0.5 and within2 >= 0.99 and r["max"] <= 8
    print("%s-%s %-8s mean %.3f, %.2f%% within 2, max %d: %s" % (
        kind, tess, shading, r["mean"], 100 * within2, r["max"], "within the bounds" if ok else "outside"))
    if ok != (shading == "adaptive") and not (orbit and shading == "vertex"):
        failed = True
sys.exit(1 if failed else 0)
