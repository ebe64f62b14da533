#!/usr/bin/env python3
"""The folder layering of README.md's "Layers" table, checked against every include line.

  scripts/check_layering.py [SOURCE_DIR]

Each row of the table names a folder and the folders it may include besides itself ("ground"
stands for the ground rows). A file belongs to the longest folder of the table that contains it;
tests/ may include anything. Fails (exit 1) when a row names a folder below it in the table or an
unknown one (the graph would not be layered), when a source file lies in no folder of the table,
or when a file includes a folder its row does not allow; exit 2 when the table cannot be read.
"""
import os
import re
import sys

from check_report import finish

SOURCES = (".cpp", ".hpp", ".h", ".cc")
SKIP = ("tests", "build", ".git", "examples", "docs", "scripts", "cmake")


def read_table(readme):
    text = open(readme, encoding="utf-8").read()
    m = re.search(r"^## Layers\n(.*?)(?=^## |\Z)", text, re.S | re.M)
    if not m:
        sys.exit(f"check_layering: {readme}: no '## Layers' section")
    rows, ground = [], []
    for line in m.group(1).splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) != 2 or not cells[0].startswith("`"):
            continue
        folder = cells[0].strip("`")
        allowed = [a.strip().strip("`") for a in cells[1].split(",") if a.strip() and a.strip() != "—"]
        rows.append((folder, allowed))
    for folder, allowed in rows:  # the ground: the rows before the first that stands on it
        if "ground" in allowed:
            break
        ground.append(folder)
    if not rows:
        sys.exit(f"check_layering: {readme}: the Layers table has no rows")
    return rows, ground


def check_table(rows):
    errors, seen = [], set()
    for folder, allowed in rows:
        for a in allowed:
            if a == "ground":
                continue
            if a not in seen:
                where = "below it" if a in dict(rows) else "not in the table"
                errors.append(f"README.md Layers: {folder} may include {a}, which is {where}")
        seen.add(folder)
    return errors


def unit_of(path, folders):
    best = None
    for f in folders:
        if path == f or path.startswith(f + "/"):
            if best is None or len(f) > len(best):
                best = f
    return best


def main(argv):
    root = os.path.abspath(argv[1] if len(argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    rows, ground = read_table(os.path.join(root, "README.md"))
    errors = check_table(rows)
    allowed = {f: set(ground if "ground" in a else []) | {x for x in a if x != "ground"} for f, a in rows}
    folders = [f for f, _ in rows]
    include = re.compile(r'^\s*#\s*include\s*"([^"]+)"')
    files = 0
    for top in sorted(os.listdir(root)):
        if top in SKIP or top.startswith(".") or not os.path.isdir(os.path.join(root, top)):
            continue
        for dirpath, _, names in os.walk(os.path.join(root, top)):
            for name in sorted(names):
                if not name.endswith(SOURCES):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), root)
                unit = unit_of(os.path.dirname(rel), folders)
                files += 1
                if unit is None:
                    errors.append(f"{rel}: in no folder of README.md's Layers table")
                    continue
                for n, line in enumerate(open(os.path.join(root, rel), encoding="utf-8", errors="replace"), 1):
                    m = include.match(line)
                    if not m:
                        continue
                    target = unit_of(os.path.dirname(m.group(1)), folders)
                    if target is None:
                        if os.path.exists(os.path.join(dirpath, m.group(1))):
                            continue  # a file beside it, included by its own name
                        errors.append(f"{rel}:{n}: includes {m.group(1)}, in no folder of the Layers table")
                    elif target != unit and target not in allowed[unit]:
                        errors.append(f"{rel}:{n}: {unit} may not include {target} ({m.group(1)})")
    return finish("check_layering", errors, f"{files} files, {len(rows)} folders: every include goes down the Layers table")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
