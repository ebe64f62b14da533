"""Mutations of cograsp's inputs for the bad-input campaign: each is a label and a way to write the
mutated input over a copy of the original. All choices come from the caller's random.Random, so a
seed fixes the campaign."""

import json
import re
import struct
import zlib

# Values a careless or hostile user writes where a number, a name or a list belongs.
BAD_SCALARS = ["0", "-1", "nan", ".nan", ".inf", "-.inf", "1e308", "-1e308", "1e-320", "abc", "1.5abc", "0x1p3",
               "[]", "[1, 2]", "{a: 1}", "''", "~", "2147483647", "-2147483648", "99999999999999999999"]
BAD_XML_NUMBERS = ["0", "-1", "nan", "inf", "-inf", "1e308", "abc", "", "1.5abc", "1e-320", "0 0", "1 2 3 4"]
NON_UTF8 = b"\xff\xfe\xc3("

YAML_VALUE = re.compile(rb"^(\s*(?:- )?[A-Za-z_][\w]*\s*:\s+)([^#\n]*?)(\s*(?:#.*)?)$")
XML_ATTRIBUTE = re.compile(rb'(\w+)="([^"]*)"')


class Mutation:
    def __init__(self, label, content=None, kind="content"):
        self.label = label
        self.content = content  # bytes, or None for kind "directory"/"missing"
        self.kind = kind

    def apply(self, path):
        if self.kind == "directory":
            path.unlink()
            path.mkdir()
        elif self.kind == "missing":
            path.unlink()
        else:
            path.write_bytes(self.content)


def file_level(data, rng):
    n = len(data)
    cut = rng.randrange(1, max(2, n))
    flip_at = rng.randrange(n)
    flipped = bytearray(data)
    flipped[flip_at] ^= 1 << rng.randrange(8)
    return [Mutation("empty file", b""), Mutation(f"truncated to {cut} of {n} bytes", data[:cut]),
            Mutation(f"bit flip at byte {flip_at}", bytes(flipped)), Mutation("a directory in its place", kind="directory"),
            Mutation("missing", kind="missing"), Mutation("only whitespace", b"   \n\n\t\n")]


def yaml_line_mutations(lines, i, rng):
    m = YAML_VALUE.match(lines[i])
    out = []
    if m:
        head, value, tail = m.groups()
        key = head.strip().decode(errors="replace")
        for bad in rng.sample(BAD_SCALARS, 3):
            out.append((f"line {i + 1}: {key} {value.decode(errors='replace')[:30]!r} -> {bad!r}",
                        head + bad.encode() + tail))
        if value.startswith(b"[") and value.endswith(b"]"):
            items = [x.strip() for x in value[1:-1].split(b",")]
            if len(items) > 1:
                out.append((f"line {i + 1}: {key}: one element fewer", head + b"[" + b", ".join(items[:-1]) + b"]" + tail))
            out.append((f"line {i + 1}: {key}: one element more", head + b"[" + b", ".join(items + [items[-1]]) + b"]" + tail))
            j = rng.randrange(len(items))
            bad = rng.choice(["nan", ".inf", "-1e308", "abc", "[]"]).encode()
            out.append((f"line {i + 1}: {key}[{j}] -> {bad.decode()}",
                        head + b"[" + b", ".join(items[:j] + [bad] + items[j + 1:]) + b"]" + tail))
        if re.fullmatch(rb"[A-Za-z_][\w.]*", value):
            out.append((f"line {i + 1}: {key}: non-UTF-8 bytes in the name", head + value[:2] + NON_UTF8 + value[2:] + tail))
    return [(label, lines[:i] + [new] + lines[i + 1:]) for label, new in out]


def yaml_structural(lines, i):
    text = lines[i].decode(errors="replace").strip()[:40]
    return [(f"line {i + 1} deleted ({text!r})", lines[:i] + lines[i + 1:]),
            (f"line {i + 1} given twice ({text!r})", lines[:i + 1] + [lines[i]] + lines[i + 1:])]


def xml_line_mutations(lines, i, rng):
    out = []
    for m in XML_ATTRIBUTE.finditer(lines[i]):
        attr, value = m.group(1), m.group(2)
        if attr in (b"name", b"link", b"type", b"filename"):
            bad = rng.choice([b"", b"nowhere", b"base_link", value + NON_UTF8])
        else:
            bad = rng.choice(BAD_XML_NUMBERS).encode()
        new = lines[i][:m.start(2)] + bad + lines[i][m.end(2):]
        out.append((f"line {i + 1}: {attr.decode()}={value.decode(errors='replace')[:24]!r} -> {bad.decode(errors='replace')!r}",
                    lines[:i] + [new] + lines[i + 1:]))
    return out


def text_mutations(data, rng, count, yaml=False, xml=False):
    """count mutations of a YAML or XML text: values, list lengths, names, lines, the file itself."""
    lines = data.split(b"\n")
    candidates = []
    for i, line in enumerate(lines):
        if not line.strip() or line.lstrip().startswith((b"#", b"<!--", b"<?")):
            continue
        if yaml:
            candidates += yaml_line_mutations(lines, i, rng)
        if xml:
            candidates += xml_line_mutations(lines, i, rng)
        candidates += yaml_structural(lines, i) if yaml else []
        if xml and rng.random() < 0.3:
            candidates += yaml_structural(lines, i)
    picked = rng.sample(candidates, min(len(candidates), max(0, count - 3)))
    result = [Mutation(label, b"\n".join(new)) for label, new in picked]
    result += rng.sample(file_level(data, rng), min(3, count))
    return result[:count]


# --- JSON (plan.json) ------------------------------------------------------------------------------


def json_leaves(doc, path=()):
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from json_leaves(v, path + (k,))
        yield path, doc
    elif isinstance(doc, list):
        for i, v in enumerate(doc[:3]):
            yield from json_leaves(v, path + (i,))
        yield path, doc
    else:
        yield path, doc


def json_mutations(doc, rng, count):
    leaves = [p for p, _ in json_leaves(doc) if p]
    out = []
    for path in rng.sample(leaves, min(count - 2, len(leaves))):
        d = json.loads(json.dumps(doc))
        parent = d
        for k in path[:-1]:
            parent = parent[k]
        old = parent[path[-1]]
        choices = ["a string", None, [], {}, -1, 0, 1e308, float("nan"), "delete"]
        if isinstance(old, list) and old:
            choices += ["shorter", "longer"]
        bad = rng.choice(choices)
        if bad == "delete":
            if isinstance(parent, dict):
                del parent[path[-1]]
            else:
                parent.pop(path[-1])
        elif bad == "shorter":
            parent[path[-1]] = old[:-1]
        elif bad == "longer":
            parent[path[-1]] = old + [old[-1]]
        else:
            parent[path[-1]] = bad
        where = ".".join(str(k) for k in path)
        out.append(Mutation(f"{where} -> {bad!r}", json.dumps(d, indent=1).encode()))
    text = json.dumps(doc, indent=1).encode()
    out += rng.sample(file_level(text, rng), 2)
    return out[:count]


# --- trajectory.csv --------------------------------------------------------------------------------


def csv_mutations(data, rng, count):
    rows = data.split(b"\n")
    header = rows[0].split(b",")
    body = [r for r in rows[1:] if r]
    out = []
    for _ in range(count - 3):
        what = rng.choice(["cell", "cell", "cell", "row deleted", "row repeated", "row short", "header swapped",
                           "header renamed"])
        r = rng.randrange(1, len(body))
        new_rows = [rows[0]] + body
        if what == "cell":
            cells = body[r].split(b",")
            c = rng.randrange(len(cells))
            bad = rng.choice([b"nan", b"inf", b"-inf", b"0x1p3", b"", b"1.5abc", b"1e308", b"-1e308", b"1e-320",
                              b"abc", b"1,2"])
            cells[c] = bad
            new_rows[r + 1] = b",".join(cells)
            label = f"row {r + 1}, column {header[c].decode()}: {bad.decode()!r}"
        elif what == "row deleted":
            del new_rows[r + 1]
            label = f"row {r + 1} deleted"
        elif what == "row repeated":
            new_rows.insert(r + 1, body[r])
            label = f"row {r + 1} repeated"
        elif what == "row short":
            new_rows[r + 1] = b",".join(body[r].split(b",")[:-2])
            label = f"row {r + 1} two cells short"
        elif what == "header swapped":
            h = list(header)
            a, b = rng.sample(range(len(h)), 2)
            h[a], h[b] = h[b], h[a]
            new_rows[0] = b",".join(h)
            label = f"header: {header[a].decode()} and {header[b].decode()} swapped"
        else:
            h = list(header)
            a = rng.randrange(len(h))
            h[a] = b"what"
            new_rows[0] = b",".join(h)
            label = f"header: {header[a].decode()} renamed"
        out.append(Mutation(label, b"\n".join(new_rows) + b"\n"))
    out += rng.sample(file_level(data, rng), 3)
    return out[:count]


# --- binary files ----------------------------------------------------------------------------------


def reseal(b):
    """A table's CRC-32 (IEEE 802.3) over every byte before it, rewritten: only the checks behind the
    CRC can catch the edit."""
    struct.pack_into("<I", b, len(b) - 4, zlib.crc32(bytes(b[:-4])) & 0xFFFFFFFF)


def table_mutations(data, rng, count):
    payload, stride = struct.unpack_from("<I", data, 48)[0], struct.unpack_from("<I", data, 56)[0]
    knots = struct.unpack_from("<I", data, 20)[0]
    out = []
    for _ in range(count - 3):
        b = bytearray(data)
        what = rng.choice(["header", "value", "value", "value", "every interior knot", "flip"])
        if what == "header":
            at = rng.choice([4, 8, 12, 13, 14, 15, 16, 20, 24, 28, 48, 52, 56, 60])
            v = rng.choice([0, 1, 0xFF, 0xFFFFFFFF, 0x7FFFFFFF])
            struct.pack_into("<B" if at in (12, 13, 14, 15) else "<I", b, at, v & (0xFF if at in (12, 13, 14, 15) else 0xFFFFFFFF))
            reseal(b)
            label = f"header byte {at} = {v:#x}, CRC repaired"
        elif what in ("value", "every interior knot"):
            offset_in_knot = 4 * rng.randrange(1, (stride - 4) // 4 + 1)
            v = rng.choice([0x7FFFFFFF, -0x80000000, 0, 1 << 28, -(1 << 28)])
            ks = range(1, knots - 1) if what == "every interior knot" else [rng.randrange(knots)]
            for k in ks:
                struct.pack_into("<i", b, payload + k * stride + offset_in_knot, v)
            reseal(b)
            label = f"{what}: value at byte {offset_in_knot} of {'each' if len(ks) > 1 else 'knot ' + str(ks[0])} = {v}, CRC repaired"
        else:
            at = rng.randrange(len(b))
            b[at] ^= 1 << rng.randrange(8)
            label = f"bit flip at byte {at}"
        out.append(Mutation(label, bytes(b)))
    out += [Mutation("empty file", b""), Mutation(f"truncated to {len(data) // 2} bytes", data[:len(data) // 2]),
            Mutation("a directory in its place", kind="directory")]
    return out[:count]


def binary_mutations(data, rng, count, header_words):
    out = []
    for _ in range(count - 3):
        b = bytearray(data)
        what = rng.choice(["header", "flip", "truncate"])
        if what == "header":
            w = rng.randrange(header_words)
            v = rng.choice([0, 1, 0xFFFFFFFF, 0x7FFFFFFF, struct.unpack_from("<I", data, 4 * w)[0] + 1])
            struct.pack_into("<I", b, 4 * w, v & 0xFFFFFFFF)
            label = f"header word {w} = {v:#x}"
        elif what == "flip":
            at = rng.randrange(len(b))
            b[at] ^= 1 << rng.randrange(8)
            label = f"bit flip at byte {at}"
        else:
            n = rng.randrange(len(b))
            b = b[:n]
            label = f"truncated to {n} bytes"
        out.append(Mutation(label, bytes(b)))
    out += [Mutation("empty file", b""), Mutation("a directory in its place", kind="directory"),
            Mutation("missing", kind="missing")]
    return out[:count]

