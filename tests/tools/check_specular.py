#!/usr/bin/env python3
"""litgl-render --specular: the option reaches litgl.

The sphere scene (specular highlights, local viewer) rendered with
`--compare` (litgl against Mesa's own lighting, which is always Blinn):
with `--specular blinn` the two agree within the render tolerance; with
`--specular phong` the highlights differ (Phong's is wider for the same
exponent), by far more than that tolerance.  A bad model is a usage error
(exit 2)."""
import os
import re
import subprocess
import sys
import tempfile


def compare(render, tmp, model):
    out = os.path.join(tmp, f"sphere-{model}.png")
    p = subprocess.run([render, "--scene", "sphere", "--size", "160x160", "--tess", "24", "--compare",
                        "--specular", model, "--out", out], capture_output=True, text=True)
    sys.stdout.write(p.stdout)
    sys.stderr.write(p.stderr)
    m = re.search(r"max difference: +(\d+) level", p.stdout)
    return p.returncode, int(m.group(1)) if m else None


def main():
    render = sys.argv[1]
    ok = True
    with tempfile.TemporaryDirectory() as tmp:
        rc, blinn = compare(render, tmp, "blinn")
        if rc != 0 or blinn is None or blinn > 2:
            print(f"FAIL: --specular blinn: exit {rc}, max difference {blinn} (want <= 2: Mesa's model)")
            ok = False
        rc, phong = compare(render, tmp, "phong")
        if rc != 0 or phong is None or phong <= 20:
            print(f"FAIL: --specular phong: exit {rc}, max difference {phong} (want > 20: not Mesa's model)")
            ok = False
    p = subprocess.run([render, "--specular", "cook-torrance"], capture_output=True, text=True)
    if p.returncode != 2:
        print(f"FAIL: --specular cook-torrance exited {p.returncode}, want 2")
        ok = False
    print("ok" if ok else "FAILED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
