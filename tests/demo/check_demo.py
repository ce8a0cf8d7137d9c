#!/usr/bin/env python3
"""litgl-demo end to end, in a window on an Xvfb this script starts and stops.

usage: check_demo.py SCENARIO DEMO RENDER IMAGE_STATS

SCENARIO is one of the functions named in SCENARIOS below.  DEMO is
litgl-demo, RENDER litgl-render (the reference pictures, drawn headlessly
through OSMesa), IMAGE_STATS tests/demo's demo-image-stats (OpenImageIO
comparisons, one key=value line).

Xvfb: started on a free display (-displayfd), stopped at the end.  When
it (or xdotool, which the live scenario types with) is missing and this
runs as root with apt-get, it is installed (debian-packages.txt lists both,
so tools/dev normally has); when it still cannot start, the test fails and
says why: it never skips.

The work directory is removed when the scenario passes and kept (its path
printed) when it fails, screenshots and all.
"""
import fcntl
import os
import re
import select
import shutil
import subprocess
import sys
import tempfile
import time

STATS_RE = re.compile(r"^litgl stats: lit_vertices=(\d+) lit_draws=(\d+) forwarded_draws=(\d+)", re.M)
MODE_RE = re.compile(r"^  (litgl fast|litgl float|litgl double|Mesa lighting) +(\d+) frames", re.M)
XVFB_START_SECONDS = 30
RUN_SECONDS = 240


class Failure(Exception):
    pass


def sanitizer_env(env):
    """In the sanitizer pass of tools/dev test, env with its preload list
    (the sanitizer runtimes and tests/sanitizer/keep_mesa.c's module, which
    keeps Mesa's libraries mapped for LeakSanitizer's check at exit)."""
    preload = os.environ.get("LITGL_SANITIZER_PRELOAD")
    if preload:
        env["LD_PRELOAD"] = preload
    return env


# ---- Xvfb -------------------------------------------------------------------

def ensure_program(program, package):
    """program's path; installs package if program is missing and we can."""
    path = shutil.which(program)
    if path:
        return path
    if os.geteuid() == 0 and shutil.which("apt-get"):
        # Several demo tests may get here at once: one installs, the rest wait.
        with open(os.path.join(tempfile.gettempdir(), "litgl-demo-apt.lock"), "w") as lock:
            fcntl.flock(lock, fcntl.LOCK_EX)
            if not shutil.which(program):
                print(f"check_demo: {program} is missing; installing the {package} package",
                      flush=True)
                env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
                cmd = ["apt-get", "install", "-y", "-qq", "--no-install-recommends", package]
                if subprocess.run(cmd, env=env).returncode != 0:
                    subprocess.run(["apt-get", "update", "-qq"], env=env)
                    subprocess.run(cmd, env=env)
        path = shutil.which(program)
        if path:
            return path
    raise Failure(f"{program} is not installed and could not be installed here; install "
                  f"the {package} package (debian-packages.txt lists it; tools/dev setup "
                  f"installs it)")


class Xvfb:
    """An Xvfb on the first free display, for the length of a with block."""

    def __init__(self, workdir):
        self.log_path = os.path.join(workdir, "xvfb.log")
        self.proc = None
        self.display = None

    def __enter__(self):
        xvfb = ensure_program("Xvfb", "xvfb")
        read_end, write_end = os.pipe()
        log = open(self.log_path, "w")
        try:
            self.proc = subprocess.Popen(
                [xvfb, "-displayfd", str(write_end), "-screen", "0", "1280x1024x24",
                 "-nolisten", "tcp", "-noreset"],
                pass_fds=(write_end,), stdin=subprocess.DEVNULL, stdout=log, stderr=log)
        finally:
            os.close(write_end)
            log.close()
        number = b""
        deadline = time.monotonic() + XVFB_START_SECONDS
        try:
            while not number.endswith(b"\n"):
                left = deadline - time.monotonic()
                ready, _, _ = select.select([read_end], [], [], max(left, 0))
                if not ready:
                    break
                chunk = os.read(read_end, 16)
                if not chunk:
                    break
                number += chunk
        finally:
            os.close(read_end)
        if not number.strip().isdigit():
            self.__exit__(None, None, None)
            with open(self.log_path) as f:
                log_text = f.read().strip()
            raise Failure(f"Xvfb did not start within {XVFB_START_SECONDS} s (exit status "
                          f"{self.proc.returncode}); its log:\n{log_text}")
        self.display = ":" + number.decode().strip()
        print(f"check_demo: Xvfb {self.display} (pid {self.proc.pid})", flush=True)
        return self

    def __exit__(self, *exc):
        if self.proc and self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()
        return False


# ---- running the tools ------------------------------------------------------

class Tools:
    def __init__(self, demo, render, image_stats, workdir):
        self.demo, self.render_exe, self.image_stats = demo, render, image_stats
        self.workdir = workdir
        self.display = None

    def run_demo(self, args, expect_status=0, env_extra=None, display=True):
        env = sanitizer_env(dict(os.environ, LITGL_STATS="1"))
        env.pop("WAYLAND_DISPLAY", None)
        env.pop("LITGL_BYPASS", None)
        env.pop("LITGL_PRECISION", None)
        if display:
            env["DISPLAY"] = self.display
        else:
            env.pop("DISPLAY", None)
        env.update(env_extra or {})
        cmd = [self.demo] + args
        print("check_demo: $ " + " ".join(cmd), flush=True)
        p = subprocess.run(cmd, cwd=self.workdir, env=env, capture_output=True, text=True,
                           timeout=RUN_SECONDS)
        sys.stdout.write(p.stdout)
        sys.stdout.write(p.stderr)
        if p.returncode != expect_status:
            raise Failure(f"litgl-demo exited {p.returncode}, expected {expect_status}")
        return p

    def render(self, out, args):
        cmd = [self.render_exe, "--out", out] + args
        env = sanitizer_env({k: v for k, v in os.environ.items()
                             if k not in ("LITGL_BYPASS", "LITGL_PRECISION")})
        p = subprocess.run(cmd, cwd=self.workdir, env=env, capture_output=True, text=True,
                           timeout=RUN_SECONDS)
        if p.returncode != 0:
            sys.stdout.write(p.stdout + p.stderr)
            raise Failure(f"litgl-render exited {p.returncode}")
        return os.path.join(self.workdir, out)

    def compare_many(self, pairs):
        """demo-image-stats for each (a, b), in one run."""
        args = [path for pair in pairs for path in pair]
        p = subprocess.run([self.image_stats] + args, capture_output=True, text=True)
        lines = p.stdout.splitlines()
        if p.returncode != 0 or len(lines) != len(pairs):
            raise Failure(f"demo-image-stats {' '.join(args)}: {p.stderr.strip()}")
        results = []
        for line in lines:
            fields = dict(kv.split("=", 1) for kv in line.split())
            results.append({k: (float(v) if "." in v else int(v)) for k, v in fields.items()})
        return results

    def compare(self, a, b):
        return self.compare_many([(a, b)])[0]

    def path(self, name):
        return os.path.join(self.workdir, name)


def litgl_stats(text):
    m = STATS_RE.search(text)
    if not m:
        raise Failure("no 'litgl stats:' line in litgl-demo's output (LITGL_STATS=1)")
    return {"lit_vertices": int(m.group(1)), "lit_draws": int(m.group(2)),
            "forwarded_draws": int(m.group(3))}


def mode_frames(p):
    """Frames per lighting mode, from litgl-demo's exit summary."""
    return {name: int(n) for name, n in MODE_RE.findall(p.stdout)}


def describe(st):
    return (f"max {st['max_diff']} levels, {st['beyond_one']} of {st['pixels']} pixels more "
            f"than 1 apart, {st['beyond_two']} more than 2, {st['differing']} differing; "
            f"mean level {st['mean_a']:.2f} vs {st['mean_b']:.2f}")


def expect_match(tools, ours, reference, what):
    st = tools.compare(ours, reference)
    print(f"check_demo: {what}: {describe(st)}", flush=True)
    if not st["match"]:
        raise Failure(f"{what}: outside the tolerance (no pixel more than 2 levels apart "
                      f"and at least 99.9% within 1): {describe(st)}")
    return st


def expect(cond, message):
    if not cond:
        raise Failure(message)


# ---- scenarios --------------------------------------------------------------

def scenario_help(tools):
    """--help lists the options and every key; bad command lines exit 2; no
    display is a clear failure, not a crash."""
    p = tools.run_demo(["--help"], display=False)
    for word in ("--frames", "--keys", "--screenshot", "--size", "--scene", "--mode",
                 "Keys", "specular", "attenuation", "spot", "two-sided", "local viewer",
                 "separate specular", "shininess", "tessellation", "orbit", "screenshot",
                 "Mesa", "Escape"):
        expect(word in p.stdout, f"--help does not mention {word!r}")
    for bad in (["--keys", "Z"], ["--frames", "0"], ["--size", "10"], ["--scene", "cube"],
                ["--mode", "slow"], ["--frames", "2", "--keys", "abc"], ["stray"],
                ["--screenshot"], ["--help=yes"]):
        q = tools.run_demo(bad, expect_status=2, display=False)
        expect("Try 'litgl-demo --help'" in q.stderr, f"{bad}: no pointer to --help")
    q = tools.run_demo(["--frames", "1"], expect_status=1, display=False)
    expect("cannot start GLFW" in q.stderr, "no display: the message does not say so")


def scenario_linkage(tools):
    """liblitgl comes before libGL in the demo's NEEDED list, and libGL is
    there at all: litgl's entry points win, and litgl's default context
    finds the GL below it with dlsym(RTLD_NEXT)."""
    readelf = shutil.which("readelf")
    expect(readelf, "readelf (binutils) is needed to read litgl-demo's NEEDED list")
    out = subprocess.run([readelf, "-d", tools.demo], capture_output=True, text=True).stdout
    needed = re.findall(r"\(NEEDED\)\s+Shared library: \[([^\]]+)\]", out)
    print(f"check_demo: NEEDED {needed}", flush=True)
    litgl = [i for i, n in enumerate(needed) if n.startswith("liblitgl.so")]
    gl = [i for i, n in enumerate(needed) if n.startswith("libGL.so")]
    expect(litgl and gl, f"liblitgl and libGL must both be in NEEDED: {needed}")
    expect(litgl[0] < gl[0], f"liblitgl must come before libGL: {needed}")


def default_view(tools, scene, size, draws_per_frame):
    """The demo's first frames are litgl-render's picture, lit by litgl."""
    frames = 3
    p = tools.run_demo(["--scene", scene, "--size", size, "--frames", str(frames),
                        "--screenshot", "demo.png"])
    ref = tools.render("render.png", ["--scene", scene, "--size", size])
    expect_match(tools, tools.path("demo.png"), ref, f"{scene} {size}: litgl-demo vs litgl-render")
    s = litgl_stats(p.stderr)
    expect(s["lit_draws"] == frames * draws_per_frame and s["forwarded_draws"] == 0,
           f"litgl should have lit {frames * draws_per_frame} draws and forwarded none: {s}")
    expect(s["lit_vertices"] > 0 and s["lit_vertices"] % frames == 0,
           f"lit vertices should be a positive multiple of {frames} frames: {s}")
    expect(mode_frames(p) == {"litgl float": frames}, f"summary: {mode_frames(p)}")


def scenario_default_teapots(tools):
    default_view(tools, "teapots", "500x600", 24)


def scenario_default_sphere(tools):
    default_view(tools, "sphere", "400x300", 1)


def scenario_default_bunny(tools):
    default_view(tools, "bunny", "360x400", 1)


def scenario_modes(tools):
    """Each precision key, and Mesa's lighting, draws what litgl-render draws
    in that mode; in Mesa's mode litgl lights nothing and forwards every draw."""
    cases = [("1", ["--precision", "fast"], "litgl fast"),
             ("3", ["--precision", "double"], "litgl double"),
             ("m", ["--mesa"], "Mesa lighting")]
    for key, render_args, name in cases:
        shot = f"demo-{key}.png"
        p = tools.run_demo(["--size", "400x480", "--keys", key, "--screenshot", shot])
        ref = tools.render(f"render-{key}.png", ["--size", "400x480"] + render_args)
        expect_match(tools, tools.path(shot), ref, f"teapots, key {key} ({name}) vs litgl-render")
        s = litgl_stats(p.stderr)
        frames = mode_frames(p)
        expect(frames == {name: 2}, f"key {key}: summary says {frames}, expected {name}: 2")
        if name == "Mesa lighting":
            expect(s["lit_vertices"] == 0 and s["lit_draws"] == 0 and
                   s["forwarded_draws"] == 48, f"Mesa's lighting went through litgl: {s}")
        else:
            expect(s["lit_draws"] == 48 and s["forwarded_draws"] == 0,
                   f"key {key}: litgl did not light both frames: {s}")


# Every key but p and q, in a sequence that ends back in the default view.
SCRIPT = ("1" "3" "4" "m" "2"           # every lighting mode
          "aa" "dd" "ss" "ee" "kk" "cc"  # each term off/on and back
          "bb" "vv" "xx" "tt" "uu"       # two-sided, local viewer, separate, texture, cut
          "adsekcbvxtu" "4" "3"          # all at once, in other modes
          "+" "+" "=" "-" "_" "-"        # shininess up and down
          "]" "]" "[" "["                # tessellation up and down
          "l" "l" "h" "h" "h" "l"        # orbit the light
          "o" " " " " "o"                # keep it orbiting, then stop
          "n" "n" "n"                    # teapots, bunny, sphere, teapots
          "r" "." "2")                   # reset the view, float mode again


def scenario_script(tools):
    """A scripted run through every key: litgl lit exactly the frames it was
    asked to (and Mesa the rest), and the final default view matches
    litgl-render's picture."""
    p = tools.run_demo(["--keys", SCRIPT, "--screenshot", "script.png"])
    frames = len(SCRIPT) + 1
    # Replay the mode and scene keys to know who lit which frame.
    scene, mode, lit_draws, forwarded = "teapots", "float", 0, 0
    next_scene = {"teapots": "bunny", "bunny": "sphere", "sphere": "teapots"}
    for key in SCRIPT + ".":
        mode = {"1": "fast", "2": "float", "3": "double", "4": "mesa", "m": "mesa"}.get(key, mode)
        if key == "n":
            scene = next_scene[scene]
        draws = 24 if scene == "teapots" else 1
        if mode == "mesa":
            forwarded += draws
        else:
            lit_draws += draws
    s = litgl_stats(p.stderr)
    print(f"check_demo: {frames} frames; litgl stats {s}; expected {lit_draws} lit draws, "
          f"{forwarded} forwarded", flush=True)
    expect(s["lit_draws"] == lit_draws and s["forwarded_draws"] == forwarded,
           f"litgl's statistics do not match the script's modes: {s}")
    expect(s["lit_vertices"] > 0, "litgl lit no vertices")
    counted = sum(mode_frames(p).values())
    expect(counted == frames, f"the summary counts {counted} frames, the script has {frames}")
    ref = tools.render("render.png", [])
    expect_match(tools, tools.path("script.png"), ref, "after the script: litgl-demo vs litgl-render")


def changes(tools, scene, size):
    """Each key changes the picture (the way it should, where the way is
    certain), and undoing it brings the default picture back exactly."""
    # (name, keys before the screenshot, keys after it, compared with, expectation)
    steps = [
        ("default", "", "", None, None),
        ("specular off", "s", "s", "default", "darker"),
        ("ambient off", "a", "a", "default", "darker"),
        ("diffuse off", "d", "d", "default", "darker"),
        ("emission on", "e", "e", "default", "brighter"),
        ("attenuation on", "k", "k", "default", "different"),
        ("spot on", "c", "c", "default", "darker"),
        ("local viewer flipped", "v", "v", "default", "different"),
        ("shininess up", "++", "--", "default", "different"),
        ("shininess down", "--", "++", "default", "different"),
        ("tessellation up", "]", "[", "default", "different"),
        ("tessellation down", "[[", "]]", "default", "different"),
        ("light orbited right", "ll", "hh", "default", "different"),
        ("light orbited left", "hh", "ll", "default", "different"),
        ("cut open", "u", "", "default", "different"),
        ("cut open, two-sided", "b", "bu", "cut open", "different"),
        ("texture", "t", "", "default", "different"),
        ("texture, separate specular", "x", "xt", "texture", "brighter"),
        ("mode fast", "1", "2", "default", "same"),
        ("default again", "", "", "default", "identical"),
    ]
    keys = "".join(before + "p" + after for _, before, after, _, _ in steps)
    tools.run_demo(["--scene", scene, "--size", size, "--keys", keys])
    shots = {name: tools.path(f"litgl-demo-{i + 1:03d}.png") for i, (name, *_) in enumerate(steps)}
    failed = []
    compared = [step for step in steps if step[3] is not None]
    results = tools.compare_many([(shots[name], shots[base]) for name, _, _, base, _ in compared])
    for (name, _, _, base, how), st in zip(compared, results):
        changed = st["beyond_two"] >= 0.002 * st["pixels"]
        ok = {"different": changed,
              "darker": changed and st["mean_a"] < st["mean_b"],
              "brighter": changed and st["mean_a"] > st["mean_b"],
              "same": bool(st["match"]),
              "identical": st["max_diff"] == 0}[how]
        print(f"check_demo: {scene}: {name} vs {base}: expected {how}: "
              f"{'ok' if ok else 'NO'}: {describe(st)}", flush=True)
        if not ok:
            failed.append(f"{name} vs {base} ({how})")
    expect(not failed, f"{scene}: keys that did not change the picture as expected: {failed}")


def window_title(xdotool, display, window):
    p = subprocess.run([xdotool, "getwindowname", window], capture_output=True, text=True,
                       env=dict(os.environ, DISPLAY=display))
    return p.stdout.strip()


def wait_for_title(xdotool, display, window, words, seconds=60):
    deadline = time.monotonic() + seconds
    title = ""
    while time.monotonic() < deadline:
        title = window_title(xdotool, display, window)
        if all(w in title for w in words):
            return title
        time.sleep(0.2)
    raise Failure(f"the window title never showed {words}; it says: {title!r}")


def scenario_live(tools):
    """Real key presses (X events typed with xdotool) go through the same
    handler as --keys: the title follows them, Escape quits, and the
    screenshot saved on the way out is the one the same keys give as a
    script.  The title shows the mode, the frame time and the vertex count."""
    xdotool = ensure_program("xdotool", "xdotool")
    env = sanitizer_env(dict(os.environ, LITGL_STATS="1", DISPLAY=tools.display))
    env.pop("WAYLAND_DISPLAY", None)
    cmd = [tools.demo, "--scene", "sphere", "--size", "320x320", "--screenshot", "live.png"]
    print("check_demo: $ " + " ".join(cmd) + " (typed into)", flush=True)
    demo = subprocess.Popen(cmd, cwd=tools.workdir, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    try:
        found = subprocess.run([xdotool, "search", "--sync", "--name", "^litgl-demo"],
                               capture_output=True, text=True, timeout=60,
                               env=dict(os.environ, DISPLAY=tools.display))
        window = found.stdout.split()[0] if found.stdout.split() else None
        expect(window, f"no litgl-demo window appeared: {found.stderr.strip()}")
        title = wait_for_title(xdotool, tools.display, window, ["ms", "lit by litgl"])
        print(f"check_demo: title: {title}", flush=True)
        expect(re.search(r"litgl float .*draw \d+\.\d+ ms, frame \d+\.\d+ ms \| "
                         r"\d+k? vertices, \d+k? lit by litgl", title),
               f"the title lacks the mode, frame time or vertex counts: {title!r}")
        for key, word in (("s", "-spec"), ("v", "-local"), ("3", "litgl double"),
                          ("Right", "light 15 deg")):
            subprocess.run([xdotool, "key", "--window", window, key], check=True,
                           env=dict(os.environ, DISPLAY=tools.display))
            title = wait_for_title(xdotool, tools.display, window, [word])
            print(f"check_demo: after {key}: {title}", flush=True)
        subprocess.run([xdotool, "key", "--window", window, "Escape"], check=True,
                       env=dict(os.environ, DISPLAY=tools.display))
        out, _ = demo.communicate(timeout=60)
    finally:
        if demo.poll() is None:
            demo.kill()
            demo.communicate()
    sys.stdout.write(out)
    expect(demo.returncode == 0, f"litgl-demo exited {demo.returncode} after Escape")
    expect(litgl_stats(out)["lit_draws"] > 0, "litgl lit nothing")
    tools.run_demo(["--scene", "sphere", "--size", "320x320", "--keys", "sv3l",
                    "--screenshot", "script.png"])
    st = tools.compare(tools.path("live.png"), tools.path("script.png"))
    print(f"check_demo: typed vs scripted: {describe(st)}", flush=True)
    expect(st["max_diff"] == 0, f"typed keys and --keys disagree: {describe(st)}")


# Views for the parity scenario: each term, switch and step, and mixtures.
PARITY_VIEWS = ["", "s", "a", "d", "e", "k", "c", "v", "++", "--", "]", "[[", "ll",
                "u", "ub", "t", "tx", "kc", "adse", "kcbvxt"]
UNDO = {"+": "-", "-": "+", "]": "[", "[": "]", "l": "h", "h": "l"}


def parity_keys():
    """The keys of the parity run and, per view, the numbers of its litgl
    and Mesa screenshots.  Each key draws a frame, so the run takes the
    fewest: the two screenshots of a view are a mode switch apart, the
    next view starts in the mode the last one ended in, and it is reached
    from the last by adding keys when it extends it, else by undoing the
    last.  The same views as a return to the default after each: a view's
    keys undone give the default picture exactly (the changes scenario)."""
    keys, shots, mesa, shot = "", [], False, 0
    last = ""
    for view in PARITY_VIEWS:
        if view.startswith(last):
            keys += view[len(last):]
        else:
            keys += "".join(UNDO.get(k, k) for k in reversed(last)) + view
        keys += "p" + ("2" if mesa else "m") + "p"
        first, second = shot + 1, shot + 2
        shots.append((view, second, first) if mesa else (view, first, second))
        shot += 2
        mesa = not mesa
        last = view
    return keys, shots


def parity(tools, scene, size):
    """In every view the keys reach, litgl's picture (float) is Mesa's own
    (bypass, key m) within the slice issue's tolerance."""
    keys, shots = parity_keys()
    tools.run_demo(["--scene", scene, "--size", size, "--keys", keys])
    failed = []
    pairs = [(tools.path(f"litgl-demo-{lit:03d}.png"), tools.path(f"litgl-demo-{mesa:03d}.png"))
             for _, lit, mesa in shots]
    for (view, _, _), st in zip(shots, tools.compare_many(pairs)):
        print(f"check_demo: {scene} keys {view!r}: litgl vs Mesa: {describe(st)}", flush=True)
        if not st["match"]:
            failed.append(view)
    expect(not failed, f"{scene}: litgl and Mesa differ beyond the tolerance in the "
                       f"views of keys {failed}")


def scenario_parity(tools):
    for scene, size in (("teapots", "320x384"), ("sphere", "256x256"), ("bunny", "300x300")):
        parity(tools, scene, size)


def scenario_keys_sphere(tools):
    changes(tools, "sphere", "320x320")


def scenario_keys_teapots(tools):
    changes(tools, "teapots", "400x480")


SCENARIOS = {
    "help": (scenario_help, False),
    "linkage": (scenario_linkage, False),
    "default-teapots": (scenario_default_teapots, True),
    "default-sphere": (scenario_default_sphere, True),
    "default-bunny": (scenario_default_bunny, True),
    "modes": (scenario_modes, True),
    "script": (scenario_script, True),
    "keys-sphere": (scenario_keys_sphere, True),
    "live": (scenario_live, True),
    "parity": (scenario_parity, True),
    "keys-teapots": (scenario_keys_teapots, True),
}


def main():
    if len(sys.argv) != 5 or sys.argv[1] not in SCENARIOS:
        print(f"usage: check_demo.py {{{'|'.join(SCENARIOS)}}} DEMO RENDER IMAGE_STATS",
              file=sys.stderr)
        return 2
    name = sys.argv[1]
    fn, needs_x = SCENARIOS[name]
    workdir = tempfile.mkdtemp(prefix=f"litgl-demo-{name}-")
    # meson passes the programs relative to the build directory; the tools
    # run in the work directory.
    demo, render, image_stats = (os.path.abspath(a) for a in sys.argv[2:5])
    tools = Tools(demo, render, image_stats, workdir)
    try:
        if needs_x:
            with Xvfb(workdir) as x:
                tools.display = x.display
                fn(tools)
        else:
            fn(tools)
    except (Failure, subprocess.TimeoutExpired) as e:
        print(f"FAIL: {name}: {e}")
        print(f"check_demo: kept {workdir}")
        return 1
    shutil.rmtree(workdir, ignore_errors=True)
    print(f"ok: {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
