#!/usr/bin/env python3
"""The campaign's verdict on both sides: each rule of the contract passes a run that keeps it and
fails one that breaks it (a campaign that cannot fail would prove nothing)."""

import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
import campaign  # noqa: E402


def verdict(rc, text, files=None, command="plan", names=("joint_line.yaml",)):
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        for name, content in (files or {}).items():
            (d / name).parent.mkdir(parents=True, exist_ok=True)
            (d / name).write_text(content)
        case = campaign.Case("scenario", "test", [command], list(names), None,
                             outputs=("out/plan.json", "out/trajectory.csv"), fresh_outputs=("out/plan.json",))
        return campaign.judge(case, d, rc, text)


def main():
    good_csv = "t,s\n0,0\n0.0004,1e-9\n"
    checks = [
        ("a refusal naming the file", verdict(2, "cograsp: error: joint_line.yaml:3: x: must be > 0"), False),
        ("a refusal naming nothing", verdict(2, "cograsp: error: something is wrong"), True),
        ("an internal error", verdict(70, "cograsp: internal error: joint_line.yaml"), True),
        ("an abort", verdict(-6, ""), True),
        ("exit 1 where plan has no such code", verdict(1, ""), True),
        ("exit 3, infeasible", verdict(3, "infeasible"), False),
        ("a sanitizer report", verdict(0, "==1==ERROR: AddressSanitizer: heap-buffer-overflow"), True),
        ("a UB report", verdict(0, "x.cpp:3:5: runtime error: signed integer overflow"), True),
        ("no answer", verdict("timeout", ""), True),
        ("a temporary file left", verdict(0, "", {"out/plan.json.tmp": "{"}), True),
        ("a refusal that wrote an output", verdict(2, "joint_line.yaml: bad", {"out/plan.json": "{}"}), True),
        ("finite outputs", verdict(0, "", {"out/trajectory.csv": good_csv, "out/plan.json": '{"a": 1, "n": "nan"}'}),
         False),
        ("NaN in a CSV", verdict(0, "", {"out/trajectory.csv": good_csv + "0.0008,nan\n"}), True),
        ("inf in a CSV", verdict(0, "", {"out/trajectory.csv": good_csv + "0.0008,-inf\n"}), True),
        ("NaN in JSON", verdict(0, "", {"out/plan.json": '{"a": NaN}'}), True),
    ]
    failed = 0
    for what, problems, should_fail in checks:
        ok = bool(problems) == should_fail
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {what}: {'; '.join(problems) or 'kept the contract'}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
