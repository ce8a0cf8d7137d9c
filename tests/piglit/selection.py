"""selection.py: which piglit tests litgl is measured against (the one place).

The selection is a set of rules over piglit's own profile (opengl.xml.gz),
never a hand list, so a new piglit brings its new tests in by itself:

  - every test of the groups spec@!opengl 1.0 ... 1.5;
  - every test with "dlist" in its name;
  - every fixed-function neighbour: a test whose name speaks of lighting,
    materials, normals, fog, feedback, selection, evaluators or the raster
    position (TOPICS).

A topic word also appears in names about something else; NOT_TOPIC says
which, and why.  Nothing else is left out: a test that fails under litgl
stays in.

The quick selection (meson test --suite piglit) is the lighting tests and a
deterministic sample of the rest (every QUICK_STRIDE-th test in the
profile's order).

Python 3 standard library only.
"""

import ast
import gzip
import re
import xml.etree.ElementTree as ET

DEFAULT_PROFILE = "/usr/lib/x86_64-linux-gnu/piglit/tests/opengl.xml.gz"

GROUP_RE = re.compile(r"^spec@!opengl 1\.[0-5]@")
DLIST_RE = re.compile(r"dlist", re.I)

# Each topic: a pattern over the whole test name (lower case).
TOPICS = {
    "lighting": r"light",
    "material": r"material",
    "normal": r"normal",
    "fog": r"fog",
    "feedback": r"feedback",
    "select": r"select",
    "evaluator": r"eval|map[12]|mesh",
    "raster position": r"rasterpos|raster-pos|window_?pos",
}

# Names a topic word matches that are about something else.
NOT_TOPIC = {
    # transform feedback records shader outputs; GL_FEEDBACK is the render mode
    "feedback": r"transform[-_ ]?feedback|xfb",
    # texture mip-level selection, not GL_SELECT
    "select": r"miplevel-selection",
    # "normal" is a blit mode here (as opposed to "scaled"), not a normal vector
    "normal": r"clip-and-scissor-blit \d+ normal",
    # glx-pixmap13-life: "map1" inside "pixmap13"
    "evaluator": r"pixmap",
}

# The lighting tests, which light with the fixed-function pipeline: litgl
# must light each (LITGL_STATS lit_vertices > 0).  The lighting, material
# and normal topics less the tests that draw with GLSL shaders, which
# litgl does not light (glsl-light-model, gl-2.0-shader-materials,
# glsl-vs-normalscale).
LIGHTING_RE = re.compile(r"light|material|normal")
SHADER_RE = re.compile(r"glsl|shader")

QUICK_STRIDE = 8


class Test:
    """One piglit test of the profile."""

    def __init__(self, name, command, concurrent, index):
        self.name = name
        self.command = command  # argv, binary first (a name in piglit's bin/)
        self.concurrent = concurrent
        self.index = index  # position in the profile

    def __repr__(self):
        return f"Test({self.name!r})"


def load_profile(path=DEFAULT_PROFILE):
    """Every test of a piglit XML profile, in its order."""
    opener = gzip.open if path.endswith(".gz") else open
    with opener(path) as f:
        root = ET.parse(f).getroot()
    tests = []
    for i, t in enumerate(root.iter("Test")):
        opts = {o.get("name"): o.get("value") for o in t.findall("option")}
        command = ast.literal_eval(opts.get("command", "[]"))
        tests.append(Test(t.get("name"), [str(c) for c in command],
                          opts.get("run_concurrent", "True") == "True", i))
    return tests


def topics(name):
    """The fixed-function topics a test's name is about."""
    low = name.lower()
    found = []
    for topic, pattern in TOPICS.items():
        if re.search(pattern, low) and not (topic in NOT_TOPIC and re.search(NOT_TOPIC[topic], low)):
            found.append(topic)
    return found


def reasons(name):
    """Why a test is in the selection (empty: it is not)."""
    why = []
    if GROUP_RE.search(name):
        why.append("group " + name.split("@")[1])
    if DLIST_RE.search(name):
        why.append("dlist")
    why += topics(name)
    return why


def is_lighting(name):
    low = name.lower()
    return bool(LIGHTING_RE.search(low)) and not SHADER_RE.search(low) and any(
        t in ("lighting", "material", "normal") for t in topics(name))


def full_selection(profile):
    return [t for t in profile if reasons(t.name)]


def quick_selection(profile):
    """The lighting tests and every QUICK_STRIDE-th other selected test."""
    full = full_selection(profile)
    return [t for i, t in enumerate(full) if is_lighting(t.name) or i % QUICK_STRIDE == 0]


if __name__ == "__main__":
    import sys

    prof = load_profile(sys.argv[1] if len(sys.argv) > 1 else DEFAULT_PROFILE)
    full = full_selection(prof)
    for t in full:
        print(f"{t.name}\t{', '.join(reasons(t.name))}{'  [lighting]' if is_lighting(t.name) else ''}")
    print(f"{len(full)} selected of {len(prof)}; quick: {len(quick_selection(prof))}; "
          f"lighting: {sum(is_lighting(t.name) for t in full)}", file=sys.stderr)
