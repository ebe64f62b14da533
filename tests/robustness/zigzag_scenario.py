#!/usr/bin/env python3
"""Writes the paper's moderate scenario with its path replaced by N zig-zag waypoints (issue 22: a
thousand of them took minutes without a word, a dense solve of the spline's 6000 equations).

usage: zigzag_scenario.py SOURCE_DIR N OUT.yaml"""

import sys
from pathlib import Path


def main():
    source, n, out = Path(sys.argv[1]), int(sys.argv[2]), Path(sys.argv[3])
    text = (source / "examples" / "paper_moderate.yaml").read_text()
    start, end = text.index("  waypoints:\n"), text.index("\npower_W")
    lines = ["  waypoints:"]
    for i in range(n):
        y, z = 0.2 * i / (n - 1), 0.50 + (0.02 if i % 2 else 0.0)
        lines.append(f"    - {{xyz_m: [0.0, {y:.6f}, {z:.3f}], rpy_deg: [0, 0, 0]}}")
    text = text[:start] + "\n".join(lines) + "\n" + text[end:]
    out.write_text(text.replace("robots/", str(source / "examples" / "robots") + "/"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
