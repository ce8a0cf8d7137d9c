#!/usr/bin/env python3
"""The image module (tools/common/image.c): loaded on first use, named by
LITGL_IMAGE_MODULE when set.

Usage: check_image_module.py LITGL_RENDER MODULE LITGL_CONFORM

A litgl-conform sweep, which writes no image, loads neither the module
nor OpenImageIO; a litgl-render told to use a module that does not exist fails with a message naming
the module and writes no file; one named the built module writes its PNG
through it."""
import glob
import os
import subprocess
import sys
import tempfile


def opened(log_prefix, name):
    """The paths the dynamic loader opened whose file name is `name`."""
    found = set()
    for log in glob.glob(log_prefix + ".*"):
        for line in open(log, errors="replace"):
            f = line.split("file=", 1)
            if len(f) == 2:
                path = f[1].split(" ", 1)[0]
                if os.path.basename(path).startswith(name):
                    found.add(os.path.realpath(path))
    return found


def main():
    render, module, conform = sys.argv[1], os.path.realpath(sys.argv[2]), sys.argv[3]
    failures = []

    def check(ok, what):
        print(("ok: " if ok else "FAIL: ") + what)
        if not ok:
            failures.append(what)

    with tempfile.TemporaryDirectory() as tmp:
        base = dict(os.environ)
        base.pop("LITGL_IMAGE_MODULE", None)
        args = [render, "--scene", "sphere", "--size", "32x32"]

        log = os.path.join(tmp, "no-image")
        p = subprocess.run([conform, "sweep", "--seed", "1", "--count", "1"], capture_output=True, text=True,
                           env=dict(base, LD_DEBUG="files", LD_DEBUG_OUTPUT=log))
        check(p.returncode == 0, f"litgl-conform sweep runs ({p.stderr.strip()[:200]})")
        check(not opened(log, "liblitgl-image.so") and not opened(log, "libOpenImageIO"),
              "without an image to read or write, neither the image module nor OpenImageIO is loaded")

        missing = os.path.join(tmp, "nowhere", "liblitgl-image.so")
        png = os.path.join(tmp, "missing.png")
        p = subprocess.run(args + ["--out", png], capture_output=True, text=True,
                           env=dict(base, LITGL_IMAGE_MODULE=missing))
        check(p.returncode != 0, f"a missing module named by LITGL_IMAGE_MODULE fails (exit {p.returncode})")
        check("image module" in p.stderr and missing in p.stderr,
              f"the message names the image module and the path tried: {p.stderr.strip()[:300]}")
        check(not os.path.exists(png), "and no image is written")

        log = os.path.join(tmp, "named")
        png = os.path.join(tmp, "named.png")
        p = subprocess.run(args + ["--out", png], capture_output=True, text=True,
                           env=dict(base, LITGL_IMAGE_MODULE=module, LD_DEBUG="files", LD_DEBUG_OUTPUT=log))
        check(p.returncode == 0 and os.path.getsize(png) > 0,
              f"the module named by LITGL_IMAGE_MODULE writes the PNG ({p.stderr.strip()[:200]})")
        check(opened(log, "liblitgl-image.so") == {module}, "through that module")
    print("ok" if not failures else f"FAILED ({len(failures)})")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
