#!/usr/bin/env python3
"""help2roff.py OUT NAME SUMMARY [--note TEXT] [--hide PATH] -- COMMAND...:
a man page (section 1) for NAME written from what `COMMAND --help` prints,
so the page says what the tool says.  The first "usage:" line becomes the
synopsis, the rest the description, kept as preformatted text.  --hide
replaces a build-time path in the help (the reference data's default
folder) with a description of it."""

import argparse
import subprocess
import sys

OTHERS = ["litgl-run", "litgl-compare", "litgl-render", "litgl-demo", "litgl-bench"]


def roff_text(line):
    line = line.replace("\\", "\\e")
    if line.startswith((".", "'")):
        line = "\\&" + line
    return line


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("out")
    ap.add_argument("name")
    ap.add_argument("summary")
    ap.add_argument("--version", default="")
    ap.add_argument("--note", action="append", default=[])
    ap.add_argument("--hide", action="append", default=[])
    argv = sys.argv[1:]
    if "--" not in argv:
        sys.exit("help2roff.py: no -- COMMAND")
    cut = argv.index("--")
    a = ap.parse_args(argv[:cut])
    cmd = argv[cut + 1:]
    p = subprocess.run(cmd + ["--help"], capture_output=True, text=True, timeout=60,
                       env={"PATH": "/usr/bin:/bin", "LANG": "C"})
    if p.returncode != 0 or not p.stdout.strip():
        sys.exit(f"help2roff.py: '{' '.join(cmd)} --help' exited {p.returncode}: {p.stderr[-300:]}")
    text = p.stdout
    for path in a.hide:
        text = text.replace(path, "the source checkout's ../shared/data")
    lines = text.rstrip("\n").split("\n")
    synopsis = ""
    if lines and lines[0].lower().startswith("usage:"):
        synopsis = lines.pop(0).split(None, 1)[1]
        while lines and not lines[0].strip():
            lines.pop(0)
    page = [f'.TH {a.name.upper()} 1 "" "litgl {a.version}" "litgl"',
            ".SH NAME", f"{a.name} \\- {a.summary}"]
    if synopsis:
        page += [".SH SYNOPSIS", roff_text(synopsis)]
    page += [".SH DESCRIPTION", ".nf"] + [roff_text(l) for l in lines] + [".fi"]
    if a.note:
        page += [".SH NOTES"] + [roff_text(n) + "\n.PP" for n in a.note]
        page[-1] = page[-1][: -len("\n.PP")]
    page += [".SH SEE ALSO", ", ".join(f"\\fB{o}\\fR(1)" for o in OTHERS if o != a.name)]
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(page) + "\n")


if __name__ == "__main__":
    main()
