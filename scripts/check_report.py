"""The ending the source checks share: each problem on its own line on stderr and exit 1, or one
summary line on stdout and exit 0."""
import sys


def finish(tool, problems, summary):
    for p in problems:
        print(f"{tool}: {p}", file=sys.stderr)
    if problems:
        return 1
    print(f"{tool}: {summary}")
    return 0
