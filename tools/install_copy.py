#!/usr/bin/env python3
"""install_copy.py IN OUT NAME=VALUE...: copy the script IN to OUT (mode
0755) with each line that starts with "NAME=" replaced by NAME=VALUE (the
value quoted for sh and Python alike).  meson uses it to give the installed
litgl-run and litgl-compare their paths relative to the bindir."""

import os
import sys


def main():
    src, dst, *pairs = sys.argv[1:]
    values = dict(p.split("=", 1) for p in pairs)
    out = []
    seen = set()
    for line in open(src, encoding="utf-8"):
        for name, value in values.items():
            if line.startswith(name + "="):
                line = f"{name}='{value}'\n"
                seen.add(name)
        out.append(line)
    missing = set(values) - seen
    if missing:
        sys.exit(f"install_copy.py: no line '{'=, '.join(sorted(missing))}=' in {src}")
    with open(dst, "w", encoding="utf-8") as f:
        f.writelines(out)
    os.chmod(dst, 0o755)


if __name__ == "__main__":
    main()
