#!/usr/bin/env python3
"""The controller's budgets, CPU and CAN bus side by side, measured, against their limits.

  scripts/budget.py [BUILD_DIR] [--limits FILE] [--host-cycles N] [--json FILE]

BUILD_DIR is the host build (default build/host) with its Cortex-M trees. Measured here:
  - instructions per controller cycle of the replay image under qemu -icount (SysTick, calibrated
    against a block of 10,000 instructions), over the whole recorded SIL run: min, max, spread;
  - where they go (the cycle_profile image);
  - the worst-case stack depth (scripts/stack_depth.py over GCC's call-graph files);
  - flash and RAM of the image (arm-none-eabi-size), the SIL recording (test data) left out;
  - the host build's cycle time over many cycles (cograsp replay --timing-cycles): median, max;
  - the CAN bus time per cycle of the limits file's bus configuration (cograsp bus-budget).
Exits 1 when a limit is passed, 2 when something cannot be measured.
"""
import json
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    return r.returncode, r.stdout + r.stderr


def fail(message):
    print("budget: error: " + message, file=sys.stderr)
    sys.exit(2)


def qemu(machine, image):
    rc, out = run(["qemu-system-arm", "-M", machine, "-nographic", "-monitor", "none", "-semihosting-config",
                   "enable=on,target=native", "-icount", "shift=0", "-kernel", image], timeout=300)
    if rc != 0:
        fail(f"{image} under qemu exited {rc}:\n{out[-2000:]}")
    return out


def main(argv):
    build, limits_file, host_cycles, json_out = "build/host", None, 1000000, None
    it = iter(argv)
    for a in it:
        if a == "--limits":
            limits_file = next(it)
        elif a == "--host-cycles":
            host_cycles = int(next(it))
        elif a == "--json":
            json_out = next(it)
        elif a.startswith("-"):
            sys.exit(__doc__)
        else:
            build = a
    limits_file = limits_file or os.path.join(ROOT, "firmware/targets/mps2/budget_m7.json")
    try:
        L = json.load(open(limits_file))
    except (OSError, ValueError) as e:
        fail(f"{limits_file}: {e}")
    tree = os.path.join(build, "firmware-" + L["core"])
    image = os.path.join(tree, "firmware/targets/controller_replay.elf")
    profile_image = os.path.join(tree, "firmware/targets/cycle_profile.elf")
    cli = os.path.join(build, "cograsp")
    for f in (image, profile_image, cli):
        if not os.path.exists(f):
            fail(f"{f} is missing: build the host preset first (cmake --build {build})")

    # CPU: instructions per cycle in the image.
    out = qemu(L["machine"], image)
    cal = re.search(r"# calibration ticks per 10000 instructions (\d+)", out)
    ticks = re.search(r"# ticks all cycles (\d+) min (\d+) max (\d+) mean (\d+)", out)
    if not cal or not ticks:
        fail("the replay image printed no timing lines")
    per_tick = 10000 / int(cal.group(1))
    cycles = int(ticks.group(1))
    i_min, i_max, i_mean = (int(ticks.group(k)) * per_tick for k in (2, 3, 4))
    spread = (i_max - i_min) / i_mean
    parts = [(m.group(1), int(m.group(2))) for m in re.finditer(r"# part (\S+) instructions (\d+)",
                                                                 qemu(L["machine"], profile_image))]

    # Stack along the call graph, from reset and from the cycle.
    ci_dirs = [os.path.join(tree, d) for d in ("firmware/targets/CMakeFiles/controller_replay.dir",
                                               "firmware/targets/CMakeFiles/cograsp_mps2_runtime.dir",
                                               "firmware/CMakeFiles", "tables/CMakeFiles")]
    with tempfile.TemporaryDirectory() as tmp:
        stack_json = os.path.join(tmp, "stack.json")
        rc, stack_out = run([sys.executable, os.path.join(ROOT, "scripts/stack_depth.py"), *ci_dirs,
                             "--root", "^reset_handler$", "--root", r"Controller<.*>::step\(", "--json", stack_json])
        if not os.path.exists(stack_json):
            fail("stack_depth.py: " + stack_out)
        stack = json.load(open(stack_json))
        # Host cycle time and the bus budget.
        host_json = os.path.join(tmp, "host.json")
        rc, host_out = run([cli, "replay", os.path.join(build, "replay/sil/replay.bin"), "--table",
                            os.path.join(build, "replay/plan/table.bin"), "--out", os.path.join(tmp, "lines.txt"),
                            "--timing-cycles", str(host_cycles), "--timing-json", host_json])
        if rc != 0 or not os.path.exists(host_json):
            fail("cograsp replay: " + host_out)
        host = json.load(open(host_json))
        bus_json = os.path.join(tmp, "bus.json")
        bus_config = os.path.join(ROOT, L["bus_config"])
        rc, bus_out = run([cli, "bus-budget", bus_config, "--json-file", bus_json])
        if not os.path.exists(bus_json):
            fail("cograsp bus-budget: " + bus_out)
        bus = json.load(open(bus_json))

    # Memory of the image, the recording (test data) apart.
    rc, size_out = run(["arm-none-eabi-size", "-A", "-d", image])
    sections = {m.group(1): int(m.group(2)) for m in re.finditer(r"^(\.\S+)\s+(\d+)\s+\d+", size_out, re.M)}
    flash = sum(sections.get(s, 0) for s in (".isr_vector", ".text", ".rodata", ".ARM.exidx", ".init_array", ".data"))
    ram = sum(sections.get(s, 0) for s in (".data", ".bss", ".stack"))
    recording = sections.get(".replay_recording", 0)

    checks = []  # (what, measured text, limit text, ok)

    def check(what, value, limit, fmt, ok):
        checks.append((what, fmt(value), fmt(limit), ok))

    instr = lambda v: f"{v:,.0f}"
    check("instructions / cycle (max)", i_max, L["cycle_instructions_limit"], instr, i_max <= L["cycle_instructions_limit"])
    check("spread (max-min)/mean", spread, L["cycle_spread_limit"], lambda v: f"{100 * v:.2f} %",
          spread <= L["cycle_spread_limit"])
    worst_stack = max(s["bytes"] for s in stack)
    stack_ok = all(not s["problems"] for s in stack) and worst_stack <= L["stack_limit_bytes"]
    check("stack, worst path (B)", worst_stack, L["stack_limit_bytes"], lambda v: f"{v:,}", stack_ok)
    check("flash (B)", flash, L["flash_limit_bytes"], lambda v: f"{v:,}", flash <= L["flash_limit_bytes"])
    check("RAM incl. 64 KiB stack (B)", ram, L["ram_limit_bytes"], lambda v: f"{v:,}", ram <= L["ram_limit_bytes"])
    bus_ok = bool(bus["fits"])

    cpu_lines = [f"{'CPU (' + L['core'] + ', ' + L['machine'] + ')':<28} {'measured':>12} {'limit':>12}"]
    for what, v, lim, ok in checks:
        verdict = "ok" if ok else "OVER"
        cpu_lines.append(f"{what:<28} {v:>12} {lim:>12}  {verdict}")
    cpu_lines += [f"{'  min / mean instructions':<28} {instr(i_min):>12} {instr(i_mean):>12}",
                  f"{'  cycles measured':<28} {cycles:>12,}",
                  f"{'  time at ' + str(L['clock_hz'] // 1000000) + ' MHz, 1 IPC':<28} "
                  f"{i_max / L['clock_hz'] * 1e6:>10.1f} us {L['cycle_us']:>9} us",
                  f"{'host cycle median / max':<28} {host['median_us']:>9.2f} us {host['max_us']:>9.2f} us",
                  f"{'  host cycles timed':<28} {host['cycles']:>12,}",
                  f"{'SIL recording (test data)':<28} {recording:>12,}"]
    bus_lines = [f"{'CAN (' + os.path.basename(bus_config) + ')':<24} {'time':>9} {'of cycle':>9}"]
    for b in bus["buses"]:
        bus_lines.append(f"{b['name']:<24} {b['time_us']:>6.1f} us {100 * b['utilisation']:>7.1f} %  "
                         + ("ok" if b["fits"] else "OVER"))
    bus_lines += [f"{'margin kept free':<24} {100 * bus['margin']:>8.0f} %",
                  f"{'shortest cycle':<24} {bus['shortest_cycle_us']:>6.1f} us",
                  f"{'cycle':<24} {bus['cycle_us']:>6.0f} us  " + ("fits" if bus_ok else "DOES NOT FIT")]
    width = max(len(l) for l in cpu_lines) + 4
    for k in range(max(len(cpu_lines), len(bus_lines))):
        left = cpu_lines[k] if k < len(cpu_lines) else ""
        right = bus_lines[k] if k < len(bus_lines) else ""
        print(f"{left:<{width}}{right}")
    if parts:
        print("\nwhere one robot's cycle goes (cycle_profile image, instructions):")
        for name, n in parts:
            print(f"  {name:<30} {n:>9,}")
    print("\nworst stack path from " + stack[0]["root"][:60] + ":\n  " + "\n  ".join(p[:90] for p in stack[0]["path"]))

    failed = [c[0] for c in checks if c[3] is False] + ([] if bus_ok else ["CAN bus time"])
    if json_out:
        with open(json_out + ".tmp", "w") as f:
            json.dump({"instructions_max": i_max, "instructions_min": i_min, "spread": spread, "stack_bytes": worst_stack,
                       "flash_bytes": flash, "ram_bytes": ram, "host": host, "bus": bus, "parts": dict(parts),
                       "failed": failed}, f, indent=2)
        os.replace(json_out + ".tmp", json_out)
    if failed:
        print("\nbudget: OVER: " + ", ".join(failed))
        return 1
    print("\nbudget: every limit holds")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
