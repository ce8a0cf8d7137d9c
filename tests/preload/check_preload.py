#!/usr/bin/env python3
"""check_preload.py: litgl under LD_PRELOAD in real programs (suite 'preload').

One test per run, named last on the command line (see TESTS).  Each
prints what it ran and measured, and exits 0 on success, 1 on a failure.
A test that needs a Debian package installs it (as root, with apt-get) and
one that needs an X server starts Xvfb; when either cannot be done the
test fails and says why: nothing here skips.

Python 3 standard library only.
"""

import argparse
import contextlib
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import time

PIGLIT_TESTS = [
    "gl-1.0-spot-light",
    "two-sided-lighting",
    "two-sided-lighting-separate-specular",
    "gl-1.2-rescale-normal",
    "dlist-color-material",
    "draw-arrays-colormaterial",
]

STATS_RE = re.compile(r"litgl stats: lit_vertices=(\d+) lit_draws=(\d+) forwarded_draws=(\d+)")


class Failure(Exception):
    pass


def say(msg):
    print(msg, flush=True)


def check(cond, msg):
    if not cond:
        raise Failure(msg)
    say("ok: " + msg)


# ---------------------------------------------------------------------------
# Running things


# The sanitizer pass of tools/dev test: the sanitizer runtimes (a colon
# list) go first in LD_PRELOAD, ahead of the sanitizer build's liblitgl.so,
# as ASan requires of a library preloaded into a process.
SANITIZER_PRELOAD = os.environ.get("LITGL_SANITIZER_PRELOAD", "")


def instrumented(program):
    """Whether program is an executable of the sanitizer build (an ELF file
    that needs libasan)."""
    path = shutil.which(str(program)) or str(program)
    try:
        with open(path, "rb") as fh:
            data = fh.read()
    except OSError:
        return False
    return data[:4] == b"\x7fELF" and b"libasan.so" in data


def with_sanitizer_preload(cmd, env):
    """env with the sanitizer runtimes (and tests/sanitizer/keep_mesa.c's
    module) ahead of whatever it preloads; litgl-run is given them alone
    and puts litgl after them; a program of the sanitizer build gets them
    without litgl too, so the run without litgl is checked the same way."""
    if not SANITIZER_PRELOAD:
        return env
    if "LD_PRELOAD" in env:
        env["LD_PRELOAD"] = SANITIZER_PRELOAD + ":" + env["LD_PRELOAD"]
    elif os.path.basename(str(cmd[0])) == "litgl-run" or instrumented(cmd[0]):
        env["LD_PRELOAD"] = SANITIZER_PRELOAD
    return env


def run(cmd, env=None, timeout=120, expect_rc=0, what=None):
    """Run cmd; return (stdout, stderr).  Fails unless it exits expect_rc
    (None: any)."""
    rc, out, err = run_rc(cmd, env, timeout, what)
    if expect_rc is not None and rc != expect_rc:
        raise Failure(f"{what or os.path.basename(str(cmd[0]))} exited {rc}, expected {expect_rc}")
    return out, err


def run_rc(cmd, env=None, timeout=120, what=None):
    """Run cmd with the LITGL_* and LD_PRELOAD variables of this process
    replaced by env's; print its output; return (exit status, stdout,
    stderr)."""
    full_env = dict(os.environ)
    # meson test's LD_LIBRARY_PATH names build folders: a program must
    # find its libraries the way it would outside the build.
    for k in ("LD_PRELOAD", "LD_LIBRARY_PATH", "LITGL_STATS", "LITGL_BYPASS", "LITGL_CAPTURE",
              "LITGL_CAPTURE_FRAMES", "LITGL_PRECISION", "LITGL_DEBUG", "LITGL_OVERLAP",
              "LITGL_SPECULAR", "LITGL_IMAGE_MODULE"):
        full_env.pop(k, None)
    full_env.update(env or {})
    full_env = with_sanitizer_preload(cmd, full_env)
    shown = " ".join(f"{k}={v}" for k, v in (env or {}).items())
    say(f"$ {shown + ' ' if shown else ''}{' '.join(str(c) for c in cmd)}")
    try:
        p = subprocess.run([str(c) for c in cmd], env=full_env, capture_output=True, text=True,
                           timeout=timeout)
    except subprocess.TimeoutExpired:
        raise Failure(f"{what or cmd[0]} did not finish in {timeout} s")
    except OSError as e:
        raise Failure(f"cannot run {cmd[0]}: {e}")
    for line in p.stdout.splitlines():
        say("  | " + line)
    for line in p.stderr.splitlines():
        say("  ! " + line)
    return p.returncode, p.stdout, p.stderr


def stats(stderr, what):
    m = STATS_RE.findall(stderr)
    if not m:
        raise Failure(f"{what}: no 'litgl stats:' line on stderr (was litgl loaded?)")
    lit, draws, fwd = (int(x) for x in m[-1])
    return {"lit_vertices": lit, "lit_draws": draws, "forwarded_draws": fwd}


def ensure_package(binary, package):
    """binary (a command name or an absolute path), installing package if
    it is missing."""
    def present():
        return os.path.exists(binary) if os.path.isabs(binary) else shutil.which(binary)

    if present():
        return
    say(f"{binary} is missing: installing Debian package {package}")
    if os.geteuid() != 0:
        raise Failure(f"{binary} is missing and this is not root: run 'apt-get install {package}' "
                      f"(or tools/dev setup, which installs debian-packages.txt)")
    if not shutil.which("apt-get"):
        raise Failure(f"{binary} is missing and there is no apt-get to install {package}")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for cmd in (["apt-get", "update", "-qq"],
                ["apt-get", "install", "-y", "-qq", "--no-install-recommends", package]):
        p = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=900)
        if p.returncode != 0:
            raise Failure(f"'{' '.join(cmd)}' failed ({p.returncode}): {p.stderr.strip()[-500:]}")
    if not present():
        raise Failure(f"installed {package} but {binary} is still missing")


@contextlib.contextmanager
def xvfb():
    """A private X server; yields its DISPLAY."""
    ensure_package("Xvfb", "xvfb")
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1024x768x24",
                             "-nolisten", "tcp", "-noreset"],
                            pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(write_fd)
    number = b""
    deadline = time.time() + 30
    try:
        os.set_blocking(read_fd, False)
        while time.time() < deadline and not number.endswith(b"\n"):
            if proc.poll() is not None:
                raise Failure(f"Xvfb exited {proc.returncode} at start: {proc.stderr.read().decode()[-500:]}")
            try:
                chunk = os.read(read_fd, 16)
            except BlockingIOError:
                time.sleep(0.05)
                continue
            if not chunk:
                break
            number += chunk
        if not number.strip().isdigit():
            raise Failure("Xvfb did not report a display number within 30 s")
        display = ":" + number.decode().strip()
        say(f"Xvfb started on {display}")
        yield display
    finally:
        os.close(read_fd)
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


class Env:
    def __init__(self, a):
        self.lib = os.path.abspath(a.lib)
        self.module = os.path.abspath(a.capture_module)
        self.litgl_run = a.litgl_run
        self.image = a.image
        self.render = a.render
        self.source = a.source_root
        self.build = a.build_root
        self.progs = {os.path.basename(p).replace("preload-", ""): p for p in a.prog}
        self.plugin = a.plugin
        self.work = a.work

    def prog(self, name):
        return self.progs[name]

    def dir(self, name):
        d = os.path.join(self.work, name)
        shutil.rmtree(d, ignore_errors=True)
        os.makedirs(d)
        return d

    def preload(self, **extra):
        env = {"LD_PRELOAD": self.lib, "LITGL_STATS": "1",
               "LITGL_CAPTURE_MODULE": self.module}
        env.update(extra)
        return env

    def compare(self, a, b, exact):
        rc, _, _ = run_rc([self.image, "compare", a, b] + (["--exact"] if exact else []),
                          what="preload-image compare")
        check(rc == 0, f"{os.path.basename(a)} and {os.path.basename(b)} "
                       f"{'identical' if exact else 'within tolerance'}")


# ---------------------------------------------------------------------------
# The programs


def litgl_source_count(stdout):
    m = re.findall(r"functions from litgl: (\d+) of (\d+)", stdout)
    if not m:
        raise Failure("the program did not say where its functions come from")
    return sum(int(a) for a, _ in m), sum(int(b) for _, b in m)


def program_test(e, name, prog, linked, args, env=None, mesa_reference=True):
    """The program reaches GL its own way; under LD_PRELOAD litgl must light
    it (like Mesa, within the tolerance, if mesa_reference), with
    LITGL_BYPASS=1 Mesa must, and linked to litgl it must give the
    preloaded picture exactly.  Returns the preloaded picture."""
    d = e.dir(name)
    env = env or {}
    mesa = os.path.join(d, "mesa.ppm")
    out, _ = run([prog] + args + ["--out", mesa], env=env, what="the program without litgl")
    n, total = litgl_source_count(out)
    check(n == 0, f"without LD_PRELOAD none of the {total} functions is litgl's (it is not linked)")

    lit = os.path.join(d, "litgl.ppm")
    out, err = run([prog] + args + ["--expect-litgl", "--out", lit], env=e.preload(**env),
                   what="the program under LD_PRELOAD")
    n, total = litgl_source_count(out)
    check(n == total, f"under LD_PRELOAD all {total} functions it uses are litgl's")
    s = stats(err, "preloaded run")
    check(s["lit_vertices"] > 0, f"litgl lit its vertices ({s})")

    bypassed = os.path.join(d, "bypass.ppm")
    _, err = run([prog] + args + ["--out", bypassed], env=e.preload(LITGL_BYPASS="1", **env),
                 what="the program under LD_PRELOAD with LITGL_BYPASS=1")
    s = stats(err, "bypassed run")
    check(s["lit_vertices"] == 0 and s["forwarded_draws"] > 0,
          f"with LITGL_BYPASS=1 litgl lit nothing and forwarded every draw ({s})")
    e.compare(bypassed, mesa, exact=True)
    if mesa_reference:
        e.compare(lit, mesa, exact=False)

    if linked:
        linked_out = os.path.join(d, "linked.ppm")
        _, err = run([linked] + args + ["--expect-litgl", "--out", linked_out],
                     env=dict(env, LITGL_STATS="1"), what="the program linked to litgl")
        s = stats(err, "linked run")
        check(s["lit_vertices"] > 0, f"linked to litgl, litgl lit it ({s})")
        e.compare(lit, linked_out, exact=True)
    return lit


def share_test(e, name, prog, linked, args, drawn, env=None):
    """A display list compiled in one context and called from a second
    context created to share with it: litgl lights it at each call (its
    lists are shared as the backend's are), giving the picture drawn
    directly (`drawn`).
    Mesa is no reference here: its own replay of this list draws the
    back-facing disc without the back material set after the colour-
    material array draw (Mesa 22.3), unlike its immediate drawing."""
    lit = program_test(e, name + "-share", prog, linked, args + ["--share"], env=env, mesa_reference=False)
    e.compare(lit, drawn, exact=True)


def t_osmesa(e):
    for lookup in ("direct", "gpa"):
        drawn = program_test(e, "osmesa-" + lookup, e.prog("osmesa"), e.prog("osmesa-linked"),
                             ["--lookup", lookup])
    share_test(e, "osmesa", e.prog("osmesa"), e.prog("osmesa-linked"), [], drawn)


def t_egl(e):
    for lookup in ("direct", "gpa"):
        drawn = program_test(e, "egl-" + lookup, e.prog("egl"), e.prog("egl-linked"), ["--lookup", lookup])
    share_test(e, "egl", e.prog("egl"), e.prog("egl-linked"), [], drawn)


def t_glx(e):
    with xvfb() as display:
        x = {"DISPLAY": display}
        for lookup, extra in (("direct", []), ("gpa", []), ("gpa-arb", []),
                              ("direct", ["--context-current"])):
            drawn = program_test(e, f"glx-{lookup}{'-cc' if extra else ''}", e.prog("glx"),
                                 e.prog("glx-linked"), ["--lookup", lookup] + extra, env=x)
            if extra:
                share_test(e, "glx-cc", e.prog("glx"), e.prog("glx-linked"), extra, drawn, env=x)
        share_test(e, "glx", e.prog("glx"), e.prog("glx-linked"), [], drawn, env=x)


def t_dlopen(e, api):
    # The plugin by bare name: only the program's RUNPATH finds it.
    args = ["--api", api, "--plugin", os.path.basename(e.plugin)]
    env = {}
    if SANITIZER_PRELOAD:
        # Under ASan glibc sees libasan's dlopen interceptor as the caller
        # of every dlopen, with or without litgl, so no program's RUNPATH
        # is searched (google/sanitizers#1219, LLVM bug 27790): the
        # plugin's folder is named in LD_LIBRARY_PATH instead, and the
        # RUNPATH is checked in the plain pass only.
        env["LD_LIBRARY_PATH"] = os.path.dirname(os.path.abspath(e.plugin))
        say("note: under ASan the plugin is found through LD_LIBRARY_PATH, not the RUNPATH")
    if api != "glx":
        program_test(e, "dlopen-" + api, e.prog("dlopen"), None, args, env=env)
        return
    with xvfb() as display:
        for extra in ([], ["--context-current"]):
            program_test(e, f"dlopen-glx{'-cc' if extra else ''}", e.prog("dlopen"), None, args + extra,
                         env=dict(env, DISPLAY=display))


def t_share_buffers(e):
    """A buffer object made in one OSMesa context, drawn lit from a second
    context created with the first as its share list: Mesa shares buffer
    objects, so litgl's copy of the buffer must be shared too."""
    d = e.dir("share-buffers")
    run([e.prog("osmesa"), "--share-buffers", "--out", os.path.join(d, "mesa.ppm")],
        what="the program without litgl")
    say("ok: without litgl the sharing context draws the buffer as the first one does")
    rc, _, err = run_rc([e.prog("osmesa"), "--share-buffers", "--out", os.path.join(d, "litgl.ppm")],
                        env=e.preload(), what="the program under LD_PRELOAD")
    s = stats(err, "shared buffer run")
    check(s["forwarded_draws"] == 0, f"litgl lit the draw from the sharing context too ({s})")
    check(rc == 0, "the sharing context's picture is the first context's")


# ---------------------------------------------------------------------------
# Capture


def frames_in(d):
    return sorted(f for f in os.listdir(d) if f.endswith(".png"))


def capture_test(e, name, prog, env=None):
    env = env or {}
    for frames, expected in (("2-3", ["frame-000002.png", "frame-000003.png"]),
                             ("3-", ["frame-000003.png", "frame-000004.png"]),
                             ("-1", ["frame-000001.png"]),
                             ("4", ["frame-000004.png"])):
        d = e.dir(f"{name}-{frames}")
        cap = os.path.join(d, "frames")
        last = os.path.join(d, "last.ppm")
        _, err = run([prog, "--frames", "4", "--out", last],
                     env=e.preload(LITGL_CAPTURE=cap, LITGL_CAPTURE_FRAMES=frames, **env),
                     what="the program with LITGL_CAPTURE")
        check(stats(err, "capture run")["lit_vertices"] > 0, "litgl lit the captured frames")
        got = frames_in(cap) if os.path.isdir(cap) else []
        check(got == expected, f"LITGL_CAPTURE_FRAMES={frames} of 4 frames wrote {expected} (got {got})")
        # The scene is the same every frame: each capture is the last frame.
        e.compare(os.path.join(cap, expected[-1]), last, exact=True)

    # Capture is A/B too: under bypass it is Mesa's picture.
    d = e.dir(name + "-bypass")
    cap = os.path.join(d, "frames")
    last = os.path.join(d, "last.ppm")
    run([prog, "--frames", "1", "--out", last],
        env=e.preload(LITGL_CAPTURE=cap, LITGL_BYPASS="1", **env), what="capture with LITGL_BYPASS=1")
    check(frames_in(cap) == ["frame-000001.png"], "a bypassed run is captured too")
    e.compare(os.path.join(cap, "frame-000001.png"), last, exact=True)

    # A bad range is reported and every frame captured.
    d = e.dir(name + "-badrange")
    cap = os.path.join(d, "frames")
    _, err = run([prog, "--frames", "2"],
                 env=e.preload(LITGL_CAPTURE=cap, LITGL_CAPTURE_FRAMES="3-1", **env), what="bad range")
    check("LITGL_CAPTURE_FRAMES=3-1" in err and frames_in(cap) == ["frame-000001.png", "frame-000002.png"],
          "LITGL_CAPTURE_FRAMES=3-1 is reported and every frame captured")


def t_capture(e, api):
    if api == "glx":
        with xvfb() as display:
            capture_test(e, "capture-glx", e.prog("glx"), env={"DISPLAY": display})
    else:
        capture_test(e, "capture-" + api, e.prog(api))


# ---------------------------------------------------------------------------
# Threads


def t_threads(e):
    for api in ("osmesa", "egl"):
        out, err = run([e.prog("threads"), "--api", api, "--frames", "20"], env=e.preload(),
                       what=f"two threads, two {api} contexts, under LD_PRELOAD", timeout=240)
        check("PASS" in out, f"{api}: each thread drew its own picture every time")
        check(stats(err, "threads")["lit_vertices"] > 0, f"{api}: litgl lit them")
    out, err = run([e.prog("threads"), "--api", "osmesa", "--share-buffers", "--frames", "20"], env=e.preload(),
                   what="two threads, two OSMesa contexts sharing a buffer object, under LD_PRELOAD", timeout=240)
    check("PASS" in out, "shared buffer: each thread drew its own picture every time")


def tsan_build(e):
    """A ThreadSanitizer build of litgl and preload-threads-linked, in a
    build directory of its own below this suite's."""
    d = os.path.join(e.build, "tests", "preload", "tsan")
    if not os.path.exists(os.path.join(d, "build.ninja")):
        shutil.rmtree(d, ignore_errors=True)
        run(["meson", "setup", d, e.source, "-Db_sanitize=thread", "-Db_lundef=false",
             "-Dbuildtype=debugoptimized"], timeout=600, what="meson setup (ThreadSanitizer)")
    target = "tests/preload/preload-threads-linked"
    run(["ninja", "-C", d, target], timeout=900, what="ninja (ThreadSanitizer)")
    return os.path.join(d, target)


def t_threads_tsan(e):
    if SANITIZER_PRELOAD:
        # ThreadSanitizer cannot share a process with AddressSanitizer:
        # this test builds its own TSan litgl, in the plain pass.
        say("SKIP: threads-tsan runs in the plain pass of tools/dev test")
        sys.exit(77)
    exe = tsan_build(e)
    supp = os.path.join(e.source, "tests", "preload", "tsan.supp")
    for api, extra in (("osmesa", []), ("egl", []), ("osmesa", ["--share-buffers"])):
        out, err = run([exe, "--api", api, "--frames", "10"] + extra,
                       # every lit draw of 64 vertices or more is lit on a
                       # second thread while the backend draws (overlap.c)
                       env={"TSAN_OPTIONS": f"halt_on_error=1 exitcode=66 second_deadlock_stack=1 "
                                            f"suppressions={supp}", "LITGL_OVERLAP": "64"},
                       expect_rc=None, timeout=600, what=f"two threads, two {api} contexts {extra}, under TSan")
        check("ThreadSanitizer" not in err, f"{api}: ThreadSanitizer reported nothing")
        check("PASS" in out, f"{api}: each thread drew its own picture every time")


# ---------------------------------------------------------------------------
# litgl-run, litgl-render


def t_litgl_run(e):
    out, _ = run([e.litgl_run, "--help"])
    for opt in ("--precision", "--specular", "--stats", "--bypass", "--capture", "--frames", "--overlap", "--debug",
                "--lib", "--shading", "--tolerance", "--refine-budget"):
        check(opt in out, f"--help documents {opt}")
    run([e.litgl_run, "--bogus", "true"], expect_rc=125)
    run([e.litgl_run, "--precision", "quad", "true"], expect_rc=125)
    run([e.litgl_run, "--overlap", "-1", "true"], expect_rc=125)
    run([e.litgl_run, "--specular", "cook-torrance", "true"], expect_rc=125)
    for model in ("blinn", "phong"):
        out, _ = run([e.litgl_run, "--lib", e.lib, f"--specular={model}", "--", "sh", "-c", "echo $LITGL_SPECULAR"])
        check(out.split() == [model], f"--specular {model} sets LITGL_SPECULAR")
    run([e.litgl_run, "--lib", "/nonexistent/liblitgl.so", "true"], expect_rc=125)
    # adaptive shading's options (src/refine)
    for bad in (["--shading", "phong"], ["--tolerance", "0"], ["--tolerance", "-1"], ["--refine-budget", "x"]):
        run([e.litgl_run] + bad + ["true"], expect_rc=125)
    out2, _ = run([e.litgl_run, "--lib", e.lib, "--shading=adaptive", "--tolerance", "0.5", "--refine-budget=8",
                   "--", "sh", "-c", "echo $LITGL_SHADING $LITGL_TOLERANCE $LITGL_REFINE_BUDGET"])
    check(out2.split() == ["adaptive", "0.5", "8"], "the shading options set their LITGL_* variables")
    out, _ = run([e.litgl_run, "--lib", e.lib, "--print-lib"])
    check(out.strip() == e.lib, "--print-lib names the library")
    out, _ = run([e.litgl_run, "--lib", e.lib, "--stats", "--precision=double", "--bypass", "--capture", "/x",
                  "--frames", "2-5", "--debug", "--overlap=0", "--", "sh", "-c",
                  "echo $LD_PRELOAD $LITGL_STATS $LITGL_PRECISION $LITGL_BYPASS $LITGL_CAPTURE "
                  "$LITGL_CAPTURE_FRAMES $LITGL_DEBUG $LITGL_OVERLAP"])
    preloaded = (SANITIZER_PRELOAD + ":" if SANITIZER_PRELOAD else "") + e.lib
    check(out.split() == [preloaded, "1", "double", "1", "/x", "2-5", "1", "0"],
          "each option sets its LITGL_* variable")
    # The build's own copy finds the build's library by itself.
    built = os.path.join(e.build, "tools", "litgl-run")
    out, _ = run([built, "--print-lib"])
    check(os.path.realpath(out.strip()) == os.path.realpath(e.lib), f"{built} finds {e.lib}")
    # A real program, through the wrapper.
    _, err = run([e.litgl_run, "--lib", e.lib, "--stats", e.prog("osmesa")])
    check(stats(err, "litgl-run")["lit_vertices"] > 0, "litgl-run preloads litgl into a program")


def t_render_egl(e):
    d = e.dir("render-egl")
    pics = {}
    for backend in ("osmesa", "egl"):
        pics[backend] = os.path.join(d, backend + ".png")
        out, _ = run([e.render, "--backend", backend, "--size", "250x300", "--out", pics[backend]],
                     what=f"litgl-render --backend {backend}", timeout=240)
        m = re.search(r"litgl lit (\d+) vertices", out)
        check(m and int(m.group(1)) > 0, f"--backend {backend}: litgl lit the teapots")
    e.compare(pics["egl"], pics["osmesa"], exact=False)
    out, _ = run([e.render, "--backend", "egl", "--size", "250x300", "--compare", "--strict",
                  "--out", os.path.join(d, "compare.png")], what="litgl-render --backend egl --compare",
                 timeout=240)
    check("verdict: PASS" in out, "--backend egl --compare --strict: litgl matches Mesa's lighting through EGL")


# ---------------------------------------------------------------------------
# piglit, glxgears


def piglit_binary(name):
    found = glob.glob(f"/usr/lib/*/piglit/bin/{name}")
    return found[0] if found else f"/usr/lib/x86_64-linux-gnu/piglit/bin/{name}"


def t_piglit(e, name):
    binary = piglit_binary(name)
    ensure_package(binary, "piglit")
    binary = piglit_binary(name)
    out, err = run([e.litgl_run, "--lib", e.lib, "--stats", "--", binary, "-auto", "-fbo"],
                   env={"PIGLIT_PLATFORM": "surfaceless_egl"}, expect_rc=None, what=name)
    check('"result": "pass"' in out, f"{name} passes under litgl-run")
    s = stats(err, name)
    check(s["lit_vertices"] > 0, f"litgl lit its vertices, it was not bypassed ({s})")


def t_glxgears(e):
    ensure_package("glxgears", "mesa-utils")
    ensure_package("xdotool", "xdotool")
    d = e.dir("glxgears")
    cap = os.path.join(d, "frames")
    frame = 30
    with xvfb() as display:
        env = dict(os.environ, DISPLAY=display, LITGL_CAPTURE_MODULE=e.module)
        for k in ("LD_PRELOAD", "LITGL_BYPASS"):
            env.pop(k, None)
        cmd = [e.litgl_run, "--lib", e.lib, "--stats", "--capture", cap, "--frames", f"{frame}-{frame}",
               "--", "glxgears"]
        # the sanitizer build's litgl needs the sanitizer runtimes first
        env = with_sanitizer_preload(cmd, env)
        say(f"$ DISPLAY={display} {' '.join(cmd)}")
        started = time.time()
        proc = subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        try:
            png = os.path.join(cap, f"frame-{frame:06d}.png")
            while not os.path.exists(png) and proc.poll() is None and time.time() - started < 60:
                time.sleep(0.1)
            check(os.path.exists(png), f"glxgears reached frame {frame} and litgl captured it")
            while time.time() - started < 4:  # a few seconds of running
                time.sleep(0.1)
            check(proc.poll() is None, "glxgears is still running after 4 s")
            win, _ = run(["xdotool", "search", "--sync", "--limit", "1", "--name", "^glxgears$"],
                         env={"DISPLAY": display}, timeout=20, what="xdotool search")
            # xdotool may fail after the key press: glxgears has already
            # closed the window the key release was for.  Its exit is what
            # counts.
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
    s = stats(err, "glxgears")
    check(s["lit_vertices"] > 0, f"litgl lit glxgears ({s})")
    run([e.image, "gears", png], what="preload-image gears")
    # glxgears compiles each gear into a display list once and calls the
    # three lists every frame: 18 lit draws a frame when litgl replays the
    # lists through its own pipeline, but 18 in all if the lists only kept
    # the colours litgl computed while they were compiled.
    check(s["lit_draws"] >= 18 * frame,
          f"litgl lit every frame, not only the lists' compilation: {s['lit_draws']} lit draws "
          f"for at least {frame} frames")


TESTS = {
    "litgl-run": t_litgl_run,
    "osmesa": t_osmesa,
    "egl": t_egl,
    "glx": t_glx,
    "dlopen-osmesa": lambda e: t_dlopen(e, "osmesa"),
    "dlopen-egl": lambda e: t_dlopen(e, "egl"),
    "dlopen-glx": lambda e: t_dlopen(e, "glx"),
    "capture-osmesa": lambda e: t_capture(e, "osmesa"),
    "capture-egl": lambda e: t_capture(e, "egl"),
    "capture-glx": lambda e: t_capture(e, "glx"),
    "threads": t_threads,
    "share-buffers": t_share_buffers,
    "threads-tsan": t_threads_tsan,
    "render-egl": t_render_egl,
    "glxgears": t_glxgears,
}
for _name in PIGLIT_TESTS:
    TESTS["piglit-" + _name] = lambda e, n=_name: t_piglit(e, n)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True)
    ap.add_argument("--capture-module", required=True)
    ap.add_argument("--litgl-run", required=True)
    ap.add_argument("--image", required=True)
    ap.add_argument("--render", required=True)
    ap.add_argument("--source-root", required=True)
    ap.add_argument("--build-root", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--prog", action="append", default=[])
    ap.add_argument("--plugin", required=True)
    ap.add_argument("test", choices=sorted(TESTS))
    a = ap.parse_args()
    e = Env(a)
    try:
        TESTS[a.test](e)
    except Failure as f:
        say(f"FAIL: {f}")
        return 1
    say(f"PASS: {a.test}")
    return 0


if __name__ == "__main__":
    signal.signal(signal.SIGINT, signal.SIG_DFL)
    sys.exit(main())
