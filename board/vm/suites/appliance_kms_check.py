#!/usr/bin/env python3
"""Host side of suites/appliance_kms.sh: checks the reports the guest sent back.

appliance_kms_check.py OUT_DIR LOG prints one "VMTEST <name> PASS|FAIL why" line per run and
the numbers (VM boot -> first flip, the visit's ticks and wall time) as "host-check:" lines.
"""
import json
import re
import sys
from pathlib import Path

# board/vm/visit.toml: walk up, greet, select Main Gate, the explanation begun, walk away.
VISIT_STATES = ["attract", "greet", "select", "explain", "farewell", "attract"]


def uptimes(log):
    marks = {}
    for line in log.read_text(errors="replace").replace("\r", "").splitlines():
        m = re.match(r"^VM-UPTIME (\S+) ([0-9.]+)$", line)
        if m:
            marks[m.group(1)] = float(m.group(2))
    return marks


def load(out_dir, name):
    try:
        return json.loads((out_dir / f"{name}.json").read_text())
    except (OSError, ValueError) as e:
        return str(e)


def states(report):
    return ["attract"] + [s["state"] for s in report["states"]]


def common_problems(report, api):
    d = report["display"]
    problems = []
    if f" {api}," not in report["device"]:
        problems.append(f"not on the {api} path: {report['device']}")
    if d["frames_shown"] <= 0:
        problems.append("no frame shown")
    if d["first_shown_ms"] <= 0:
        problems.append("no first frame on screen")
    ready = report["boot_ms"].get("ready", -1)
    if ready < d["first_shown_ms"]:
        problems.append(f"READY at {ready} ms, before the first frame on screen at {d['first_shown_ms']} ms")
    if d["frames_presented"] != report["ticks"]:
        problems.append(f"{d['frames_presented']} frames presented for {report['ticks']} ticks")
    return problems


def check_atomic(report):
    problems = common_problems(report, "atomic")
    d = report["display"]
    if states(report) != VISIT_STATES:
        problems.append("states " + " -> ".join(states(report)))
    visits = report["visits"]
    if len(visits) != 1 or visits[0]["destination"] != "main_gate":
        problems.append(f"not the one visit to main_gate: {visits}")
    if d["outages"] != 1 or d["outage_s"] <= 0 or d["frames_dropped_outage"] <= 0:
        problems.append(f"the hotplug was not counted as one outage: {d}")
    # Probing the card after the uevents allocates (libdrm); a tick without one never does.
    if report["heap_allocations_in_ticks"] > 64:
        problems.append(f"{report['heap_allocations_in_ticks']} heap allocations in ticks for one hotplug")
    # every frame shown or accounted for (the last flip may still be pending at exit)
    accounted = d["frames_shown"] + d["flips_missed"] + d["frames_dropped_outage"]
    if not d["frames_presented"] - 1 <= accounted <= d["frames_presented"]:
        problems.append(f"frames unaccounted for: {d}")
    return problems


def check_legacy(report):
    problems = common_problems(report, "legacy")
    if states(report)[:2] != VISIT_STATES[:2]:
        problems.append("states " + " -> ".join(states(report)))
    d = report["display"]
    if d["outages"] != 0 or d["frames_shown"] < d["frames_presented"] - 1:
        problems.append(f"frames not shown without a hotplug: {d}")
    if report["heap_allocations_in_ticks"] != 0:
        problems.append(f"{report['heap_allocations_in_ticks']} heap allocations in ticks")
    return problems


def main():
    out_dir, log = Path(sys.argv[1]), Path(sys.argv[2])
    marks = uptimes(log)
    for name, check in (("atomic", check_atomic), ("legacy", check_legacy)):
        report = load(out_dir, name)
        if isinstance(report, str):
            print(f"VMTEST appliance_{name}_report FAIL no report: {report}")
            continue
        try:
            problems = check(report)
        except (KeyError, TypeError, IndexError) as e:
            problems = [f"report lacks {e}"]
        print(f"VMTEST appliance_{name}_report " + ("PASS" if not problems else "FAIL " + "; ".join(problems)))
        d, stages = report.get("display", {}), report.get("stages", {})
        start = marks.get(f"{name}-start")
        if start is not None and d.get("first_shown_ms", -1) > 0:
            print(f"host-check: {name}: VM boot -> first flip {start + d['first_shown_ms'] / 1000:.1f} s "
                  f"(appliance start at {start:.1f} s, its first frame on screen {d['first_shown_ms'] / 1000:.1f} s later)")
        done = marks.get(f"{name}-done")
        print(f"host-check: {name}: {report.get('ticks')} ticks in {report.get('wall_s', 0):.1f} s"
              + (f", process {done - start:.1f} s" if start is not None and done is not None else "")
              + f"; boot_ms {report.get('boot_ms')}; display {d}; heap allocations in ticks "
              + f"{report.get('heap_allocations_in_ticks')}; "
              + ", ".join(f"{k} p50 {v['p50_us'] / 1000:.0f} ms" for k, v in stages.items() if v["p50_us"] > 20000))
    return 0


if __name__ == "__main__":
    sys.exit(main())
