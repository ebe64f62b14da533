#!/usr/bin/env python3
"""Worst-case stack depth of a Cortex-M image from GCC's call-graph files (-fcallgraph-info=su).

Every object of the cross build leaves <object>.ci: a VCG graph whose nodes are the functions it
defines (with their frame size, "N bytes (static)") and the functions they call. This joins the
graphs of a build tree, then walks every call path from each root and reports the deepest one.

Functions without a frame in the graphs are library code (newlib, libgcc); their frames are taken
from LIBRARY_FRAMES below (an assumption, stated in the report). A dynamic frame, an indirect call
or recursion on a path from a root makes the bound unknown, and the script fails.

  stack_depth.py DIR... --root REGEX[=LIMIT_BYTES]... [--json FILE]

DIR: directories searched for the image's .ci files (its own objects' and its libraries').
"""
import json
import os
import re
import sys

# Frames of the library functions the firmware reaches, bytes: generous bounds for newlib's
# memcpy/memset (leaf functions that push at most a few registers) and libgcc's 64-bit division.
LIBRARY_FRAMES = {"memcpy": 32, "memset": 32, "__aeabi_uldivmod": 48, "__aeabi_ldivmod": 48}

NODE = re.compile(r'node: \{ title: "([^"]*)" label: "((?:[^"\\]|\\.)*)"')
EDGE = re.compile(r'edge: \{ sourcename: "([^"]*)" targetname: "([^"]*)"')
FRAME = re.compile(r"\\n(\d+) bytes \(([a-z,]+)\)")


def key(title):
    # Defined functions are titled "file:symbol", references "symbol"; functions in anonymous
    # namespaces keep their file so that two of them with one name stay apart.
    if ":" in title and "_GLOBAL__N_" not in title:
        return title.rsplit(":", 1)[1]
    return title


def load(dirs):
    frames, names, calls = {}, {}, {}
    for root, _, files in (w for d in dirs for w in os.walk(d)):
        for f in files:
            if not f.endswith(".ci"):
                continue
            text = open(os.path.join(root, f), encoding="utf-8", errors="replace").read()
            for title, label in NODE.findall(text):
                k = key(title)
                names.setdefault(k, label.split("\\n")[0])
                m = FRAME.search(label)
                if m:
                    frames[k] = (int(m.group(1)), m.group(2))
            for src, dst in EDGE.findall(text):
                calls.setdefault(key(src), set()).add(key(dst))
    # The one indirect call the firmware makes on purpose: the startup code runs the static
    # constructors from .init_array, which are the _GLOBAL__sub_I_ functions of the objects.
    if "__indirect_call" in calls.get("reset_handler", set()):
        calls["reset_handler"].discard("__indirect_call")
        calls["reset_handler"].update(k for k in frames if k.startswith("_GLOBAL__sub_I_"))
    # The complete-object constructor or destructor (C1, D1) is an alias of the base-object one
    # (C2, D2), which is the one with a frame.
    for k in list(calls) + [d for targets in calls.values() for d in targets]:
        for a, b in (("C1E", "C2E"), ("D1E", "D2E")):
            if a in k and k not in frames and k.replace(a, b, 1) in frames:
                frames[k] = frames[k.replace(a, b, 1)]
                calls.setdefault(k, set()).add(k.replace(a, b, 1))
                frames[k] = (0, "static")
    return frames, names, calls


def worst_path(root, frames, calls, problems):
    memo, on_path = {}, set()

    def depth(fn):
        if fn in memo:
            return memo[fn]
        if fn in on_path:
            problems.add("recursion through " + fn)
            return 0, [fn]
        if fn == "__indirect_call":
            problems.add("an indirect call")
            return 0, [fn]
        if fn in frames:
            size, kind = frames[fn]
            if kind != "static":
                problems.add(f"a {kind} frame in {fn}")
        elif fn in LIBRARY_FRAMES:
            size = LIBRARY_FRAMES[fn]
        else:
            problems.add("no frame known for " + fn)
            size = 0
        on_path.add(fn)
        best = (0, [])
        for callee in sorted(calls.get(fn, ())):
            d = depth(callee)
            best = d if d[0] > best[0] else best
        on_path.discard(fn)
        memo[fn] = (size + best[0], [fn] + best[1])
        return memo[fn]

    return depth(root)


def main(argv):
    dirs, roots_spec, json_out = [], [], None
    it = iter(argv)
    for a in it:
        if a == "--json":
            json_out = next(it)
        elif a == "--root":
            roots_spec.append(next(it))
        else:
            dirs.append(a)
    if not dirs or not roots_spec:
        sys.exit(__doc__)
    frames, names, calls = load(dirs)
    if not frames:
        sys.exit(f"stack_depth: no call-graph files (.ci) under {' '.join(dirs)}")
    report, failed = [], False
    for spec in roots_spec:
        pattern, _, limit = spec.partition("=")
        roots = [k for k in frames if re.search(pattern, names.get(k, k)) or re.search(pattern, k)]
        if len(roots) != 1:
            sys.exit(f"stack_depth: root '{pattern}' matches {len(roots)} functions, not one")
        problems = set()
        total, path = worst_path(roots[0], frames, calls, problems)
        limit_bytes = int(limit) if limit else None
        ok = not problems and (limit_bytes is None or total <= limit_bytes)
        failed = failed or not ok
        print(f"stack from {names.get(roots[0], roots[0])}: {total} bytes"
              + (f" (limit {limit_bytes})" if limit_bytes else "") + ("" if ok else "  <-- FAILS"))
        for fn in path:
            size = frames.get(fn, (LIBRARY_FRAMES.get(fn, 0), "library"))[0]
            print(f"    {size:6d}  {names.get(fn, fn)}")
        for p in sorted(problems):
            print("    unknown bound: " + p)
        report.append({"root": names.get(roots[0], roots[0]), "bytes": total, "limit_bytes": limit_bytes,
                       "path": [names.get(fn, fn) for fn in path], "problems": sorted(problems), "ok": ok})
    print("library frames assumed: " + ", ".join(f"{k} {v} B" for k, v in sorted(LIBRARY_FRAMES.items())))
    if json_out:
        tmp = json_out + ".tmp"
        with open(tmp, "w") as f:
            json.dump(report, f, indent=2)
        os.replace(tmp, json_out)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
