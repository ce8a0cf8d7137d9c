#!/usr/bin/env python3
"""check_install.py: litgl as installed (suite 'install').

Each test stages `meson install --destdir` of the build into a folder of
its own and uses only what was installed there: the library, header and
litgl.pc (a program built with `pkg-config --cflags --libs litgl`), the
tools, the man pages, litgl-run under an unmodified GLX program (glxgears
under Xvfb) and litgl-compare on glxgears and on Debian's GL screensavers.
Nothing here skips: a missing package is installed (as root) or the test
fails saying why.

Python 3 standard library; Xvfb, running and checking as tests/preload does
(its check_preload.py is imported).
"""

import argparse
import csv
import glob
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "preload"))
from check_preload import Failure, check, ensure_package, run, run_rc, say, stats, xvfb  # noqa: E402

TOOLS = ["litgl-run", "litgl-render", "litgl-demo", "litgl-bench", "litgl-compare"]
SCREENSAVERS = ["superquadrics", "sproingies"]


class Stage:
    """A staged install of the build in work/NAME/stage."""

    def __init__(self, a, name):
        self.a = a
        self.dir = os.path.join(a.work, name)
        shutil.rmtree(self.dir, ignore_errors=True)
        os.makedirs(self.dir)
        self.root = os.path.join(self.dir, "stage")
        run(["meson", "install", "-C", a.build_root, "--destdir", self.root, "--no-rebuild",
             "--quiet"], timeout=300, what="meson install --destdir")
        pcs = glob.glob(os.path.join(self.root, "**", "pkgconfig", "litgl.pc"), recursive=True)
        check(len(pcs) == 1, f"one litgl.pc staged ({pcs})")
        self.pkgconfig = os.path.dirname(pcs[0])
        self.libdir = os.path.dirname(self.pkgconfig)
        runs = glob.glob(os.path.join(self.root, "**", "bin", "litgl-run"), recursive=True)
        check(len(runs) == 1, f"one litgl-run staged ({runs})")
        self.bindir = os.path.dirname(runs[0])
        self.prefix = os.path.dirname(self.bindir)

    def tool(self, name):
        return os.path.join(self.bindir, name)

    def pkg_config(self, *args):
        env = {"PKG_CONFIG_PATH": self.pkgconfig, "PKG_CONFIG_SYSROOT_DIR": self.root,
               "PKG_CONFIG_LIBDIR": self.pkgconfig}
        out, _ = run(["pkg-config"] + list(args) + ["litgl"], env=env, what="pkg-config")
        return out.strip()


# ---------------------------------------------------------------------------


def loaded_module(prefix, module):
    """True when the dynamic loader's LD_DEBUG=files log (prefix.PID)
    shows module being opened."""
    want = os.path.realpath(module)
    for log in glob.glob(prefix + ".*"):
        for line in open(log, errors="replace"):
            f = line.split("file=", 1)
            if len(f) == 2 and os.path.realpath(f[1].split(" ", 1)[0]) == want:
                return True
    return False


def t_staged(a):
    s = Stage(a, "staged")
    lib = os.path.join(s.libdir, "liblitgl.so.0")
    check(os.path.isfile(lib), f"liblitgl.so.0 in the library folder ({lib})")
    out, _ = run(["readelf", "-d", lib], what="readelf")
    check("Library soname: [liblitgl.so.0]" in out, "its soname is liblitgl.so.0")
    check(os.path.isfile(os.path.join(s.prefix, "include", "GL", "litgl.h")), "include/GL/litgl.h")
    check(os.path.isfile(os.path.join(s.libdir, "litgl", "liblitgl-capture.so")),
          "the capture module in <libdir>/litgl/")
    for t in TOOLS:
        check(os.access(s.tool(t), os.X_OK), f"{t} in bindir")
        page = os.path.join(s.prefix, "share", "man", "man1", t + ".1")
        text = open(page).read() if os.path.isfile(page) else ""
        check(text.startswith(f".TH {t.upper()} 1") and "\n.SH DESCRIPTION\n" in text,
              f"man page {t}.1")
        out, _ = run([s.tool(t), "--help"], what=f"{t} --help")
        check("usage:" in out, f"installed {t} --help prints its usage")
    frames = glob.glob(os.path.join(s.prefix, "**", "litgl-compare-frames"), recursive=True)
    check(len(frames) == 1 and "/libexec/" in frames[0], "litgl-compare-frames in libexec")

    version = s.pkg_config("--modversion")
    check(version == a.version, f"pkg-config --modversion litgl answers {version}")
    flags = s.pkg_config("--cflags", "--libs").split()
    check(f"-I{s.prefix}/include" in flags and "-llitgl" in flags,
          f"pkg-config --cflags --libs litgl point into the stage: {' '.join(flags)}")
    prog = os.path.join(s.dir, "install-prog")
    cc = os.environ.get("CC", "cc")
    run([cc, "-std=c11", "-Wall", "-Wextra", "-Werror", "-o", prog, a.prog_source] + flags
        + [f"-Wl,-rpath,{s.libdir}"], what="building against the stage")
    out, _ = run(["readelf", "-d", prog], what="readelf")
    check("[liblitgl.so.0]" in out, "the program needs liblitgl.so.0")
    out, _ = run([prog], what="install-prog")
    check("ok" in out, "the program built against the stage draws its lit quad through litgl")

    out, _ = run([s.tool("litgl-run"), "--print-lib"], what="litgl-run --print-lib")
    check(os.path.realpath(out.strip()) == os.path.realpath(lib),
          f"the staged litgl-run finds the staged library ({out.strip()})")
    out, _ = run([os.path.join(a.build_root, "tools", "litgl-run"), "--print-lib"],
                 what="build litgl-run --print-lib")
    check(os.path.realpath(out.strip()).startswith(os.path.realpath(a.build_root) + "/"),
          f"the build's litgl-run finds the build's library ({out.strip()})")

    image_module = os.path.join(s.libdir, "litgl", "liblitgl-image.so")
    check(os.path.isfile(image_module), "the image module in <libdir>/litgl/")
    png = os.path.join(s.dir, "sphere.png")
    loaded = os.path.join(s.dir, "ld-debug")
    run([s.tool("litgl-render"), "--scene", "sphere", "--size", "64x64", "--out", png],
        env={"LD_DEBUG": "files", "LD_DEBUG_OUTPUT": loaded + "-render"}, what="installed litgl-render")
    check(os.path.getsize(png) > 0, "the installed litgl-render renders the sphere (no data needed)")
    check(loaded_module(loaded + "-render", image_module),
          "the installed litgl-render wrote its PNG through the staged image module")
    frames_tool = frames[0] if frames else "litgl-compare-frames"
    env = {k: v for k, v in os.environ.items() if k not in ("LD_LIBRARY_PATH", "LITGL_IMAGE_MODULE")}
    p = subprocess.run([frames_tool], input=f"{png}\t{png}\t-\n", capture_output=True, text=True,
                       env=dict(env, LD_DEBUG="files", LD_DEBUG_OUTPUT=loaded + "-frames"), timeout=60)
    check(p.returncode == 0, f"installed litgl-compare-frames compares a PNG with itself: {p.stderr.strip()}")
    check(loaded_module(loaded + "-frames", image_module),
          "the installed litgl-compare-frames reads PNGs through the staged image module")
    rc, _, err = run_rc([s.tool("litgl-render"), "--scene", "teapots", "--out", png],
                        env={"LITGL_DATA": os.path.join(s.dir, "no-data")})
    check(rc != 0 and "--data DIR" in err,
          "without the reference data the teapots fail with a message naming --data DIR")


def t_glxgears(a):
    ensure_package("glxgears", "mesa-utils")
    ensure_package("xdotool", "xdotool")
    s = Stage(a, "glxgears")
    cap = os.path.join(s.dir, "frames")
    with xvfb() as display:
        cmd = [s.tool("litgl-run"), "--stats", "--capture", cap, "--frames", "5", "--",
               "glxgears"]
        say(f"$ DISPLAY={display} {' '.join(cmd)}")
        env = {k: v for k, v in os.environ.items()
               if not k.startswith("LITGL_") and k not in ("LD_PRELOAD", "LD_LIBRARY_PATH")}
        env["DISPLAY"] = display
        proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                text=True)
        try:
            png = os.path.join(cap, "frame-000005.png")
            started = time.time()
            while not os.path.exists(png) and proc.poll() is None and time.time() - started < 60:
                time.sleep(0.1)
            check(os.path.exists(png), "glxgears reached frame 5 and the installed capture "
                  "module wrote it")
            win, _ = run(["xdotool", "search", "--sync", "--limit", "1", "--name", "^glxgears$"],
                         env={"DISPLAY": display}, timeout=20, what="xdotool search")
            run(["xdotool", "key", "--window", win.strip(), "Escape"], env={"DISPLAY": display},
                timeout=20, expect_rc=None, what="xdotool key Escape")
            try:
                out, err = proc.communicate(timeout=20)
            except subprocess.TimeoutExpired:
                raise Failure("glxgears did not exit on Escape within 20 s")
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.communicate()
    for line in (out + err).splitlines():
        say("  | " + line)
    check(proc.returncode == 0, f"glxgears exited 0 (got {proc.returncode})")
    st = stats(err, "glxgears")
    check(st["lit_vertices"] > 0 and st["lit_draws"] >= 18 * 5,
          f"the staged litgl lit glxgears every frame ({st})")


def compare(s, name, argv, frames, every, most):
    """The staged litgl-compare on argv recorded for about `frames` frames
    (at most 60 s: a loaded machine draws slowly; a fast program
    overshoots), every `every`th compared up to `most`, starting its own
    Xvfb; returns its report's rows."""
    out_dir = os.path.join(s.dir, name)
    cmd = [s.tool("litgl-compare"), "--record-frames", str(frames), "--seconds", "60",
           "--every", str(every), "--max-frames", str(most), "--out", out_dir, "--"] + argv
    env = {"DISPLAY": ""}
    rc, out, err = run_rc(cmd, env=env, timeout=240)
    check(os.path.isfile(os.path.join(out_dir, "index.html")), f"{name}: the report is written")
    with open(os.path.join(out_dir, "frames.csv")) as f:
        rows = list(csv.DictReader(f))
    judged = [r for r in rows if r["mesa_unstable"] == "0"]
    check(len(judged) >= 2, f"{name}: at least 2 frames judged ({len(judged)} of {len(rows)})")
    bad = [r for r in judged if float(r["pct_pass"]) < 99.9]
    check(not bad, f"{name}: every judged frame has >= 99.9% of its pixels within 2 levels of "
          f"Mesa (worst: {min(float(r['pct_pass']) for r in judged):.3f}%)")
    check(rc == 0, f"{name}: litgl-compare exits 0 (got {rc})")
    check("lit_vertices=" in out and "lit_vertices=0 " not in out,
          f"{name}: litgl lit the replay")
    return out_dir, rows


def t_compare_glxgears(a):
    ensure_package("glxgears", "mesa-utils")
    ensure_package("glretrace", "apitrace")
    s = Stage(a, "compare-glxgears")
    out_dir, rows = compare(s, "glxgears", ["glxgears"], 20, 5, 6)
    # The comparison can see a difference: two different frames of the
    # same replay do differ.
    names = sorted(r["frame"] for r in rows)
    frames = glob.glob(os.path.join(s.prefix, "**", "litgl-compare-frames"), recursive=True)
    a_png, b_png = (os.path.join(out_dir, "mesa", f"{int(n):010d}.png") for n in names[-2:])
    p = subprocess.run(frames, input=f"{a_png}\t{b_png}\t-\n", capture_output=True, text=True)
    say(f"frames {names[-2]} and {names[-1]} of Mesa's replay: {p.stdout.strip()}")
    check(p.stdout.startswith("ok ") and int(p.stdout.split()[1]) > 0,
          "litgl-compare-frames reports two different gears frames as different")
    rc, _, err = run_rc([s.tool("litgl-compare"), "--precision", "bogus", "--trace",
                         os.path.join(out_dir, "glxgears.trace")], env={"DISPLAY": ""})
    check(rc == 2 and "precision" in err, "a bad litgl-run option is refused before any replay")


def t_compare_screensavers(a):
    ensure_package("glretrace", "apitrace")
    ensure_package("/usr/libexec/xscreensaver/superquadrics", "xscreensaver-gl")
    s = Stage(a, "compare-screensavers")
    for hack in SCREENSAVERS:
        compare(s, hack, [f"/usr/libexec/xscreensaver/{hack}", "-window"], 4, 1, 6)


TESTS = {
    "staged": t_staged,
    "glxgears": t_glxgears,
    "compare-glxgears": t_compare_glxgears,
    "compare-screensavers": t_compare_screensavers,
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-root", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--version", required=True)
    ap.add_argument("--prog-source", required=True)
    ap.add_argument("test", choices=sorted(TESTS))
    a = ap.parse_args()
    try:
        TESTS[a.test](a)
    except Failure as f:
        say(f"FAIL: {f}")
        return 1
    say("PASS")
    return 0


if __name__ == "__main__":
    sys.exit(main())
