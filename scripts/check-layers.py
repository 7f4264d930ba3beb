#!/usr/bin/env python3
"""Rejects includes that point up DESIGN.md's module graph (STYLE.md §1).

Each module may include itself and the modules below it:
core <- mesh <- grids; mesh <- assembly; core <- bodies;
mesh, assembly <- linalg <- fv <- flow, turbulence; everything <- sim <- app.
"""
import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Where each module's sources live, and what it may include.
MODULES = {
    "core": ("src/core", set()),
    "mesh": ("src/mesh", {"core"}),
    "grids": ("grids", {"core", "mesh"}),
    "assembly": ("assembly", {"core", "mesh"}),
    "bodies": ("bodies", {"core"}),
    "linalg": ("src/linalg", {"core", "mesh", "assembly"}),
    "fv": ("src/fv", {"core", "mesh", "assembly", "linalg"}),
    "flow": ("src/flow", {"core", "mesh", "assembly", "linalg", "fv"}),
    "turbulence": ("src/turbulence", {"core", "mesh", "assembly", "linalg", "fv"}),
    "sim": ("src/sim", {"core", "mesh", "grids", "assembly", "bodies", "linalg", "fv", "flow", "turbulence"}),
    "app": ("src/app", {"core", "mesh", "grids", "assembly", "bodies", "linalg", "fv", "flow", "turbulence", "sim"}),
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z]+)/')


def main():
    files = subprocess.run(["git", "ls-files", "*.cpp", "*.hpp"], cwd=ROOT, capture_output=True, text=True,
                           check=True).stdout.split()
    errors = []
    checked = 0
    for name, (folder, allowed) in MODULES.items():
        for f in files:
            if not f.startswith(folder + "/"):
                continue
            checked += 1
            for lineno, line in enumerate((ROOT / f).read_text().splitlines(), 1):
                m = INCLUDE.match(line)
                if m and m.group(1) in MODULES and m.group(1) != name and m.group(1) not in allowed:
                    errors.append(f"{f}:{lineno}: module '{name}' must not include '{m.group(1)}/' "
                                  f"(allowed: {', '.join(sorted(allowed)) or 'none'})")
    for e in errors:
        print(e, file=sys.stderr)
    if checked == 0:
        print("check-layers: no source files found", file=sys.stderr)
        return 1
    print(f"check-layers: {checked} files, {len(errors)} upward includes")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main())
