#!/usr/bin/env python3
"""No function longer than a limit: long algorithms are cut into named phases.

  scripts/check_function_length.py --max-lines N PATH...

PATH is a C++ file or a folder (its .cpp and .hpp files). A function's length runs from the first
line of its signature to its closing brace; lambdas and local classes count towards the function
that holds them. Exit 1 when a function is longer than N lines (each is listed), else 0.
"""
import os
import re
import sys

from check_report import finish

KEYWORDS = re.compile(r"^(namespace|class|struct|union|enum|extern)\b|^(template\s*<.*>\s*)?(class|struct|union)\b")
CONTROL = re.compile(r"^(if|for|while|switch|do|else|try|catch)\b")


def strip(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'":
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(text):
    """(name, first line, last line) of every outermost function body."""
    code = strip(text)
    found, stack = [], []  # stack of (kind, start line, header)
    header_start, line = 0, 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c in ";{}":
            if c == "{":
                header = code[header_start:i].strip()
                header = re.sub(r"^\s*#.*$", "", header, flags=re.M).strip()
                inside = any(k == "function" for k, _, _ in stack)
                if inside:
                    kind = "inner"
                elif KEYWORDS.match(header) or not header.rstrip().endswith((")", "const", "override", "noexcept",
                                                                               "final")) and "->" not in header:
                    kind = "scope" if (KEYWORDS.match(header) or not header) else "init"
                elif CONTROL.match(header) or "=" in header.split("(")[0]:
                    kind = "init"
                else:
                    kind = "function"
                first = line - header.count("\n") if header else line
                stack.append((kind, first, header))
            elif c == "}" and stack:
                kind, first, header = stack.pop()
                if kind == "function":
                    name = re.findall(r"([~\w:]+)\s*\(", header)
                    found.append((name[0] if name else "?", first, line))
            header_start = i + 1
    return found


def main(argv):
    limit, paths = None, []
    it = iter(argv[1:])
    for a in it:
        if a == "--max-lines":
            limit = int(next(it))
        else:
            paths.append(a)
    if limit is None or not paths:
        sys.exit(__doc__)
    files = []
    for p in paths:
        if os.path.isdir(p):
            files += sorted(os.path.join(p, f) for f in os.listdir(p) if f.endswith((".cpp", ".hpp")))
        else:
            files.append(p)
    longest, too_long = (0, ""), []
    for f in files:
        for name, first, last in functions(open(f, encoding="utf-8").read()):
            length = last - first + 1
            if length > longest[0]:
                longest = (length, f"{f}:{first} {name}")
            if length > limit:
                too_long.append(f"{f}:{first}: {name} is {length} lines (at most {limit})")
    return finish("check_function_length", too_long,
                  f"{len(files)} files, longest function {longest[0]} lines ({longest[1]})")


if __name__ == "__main__":
    sys.exit(main(sys.argv))
