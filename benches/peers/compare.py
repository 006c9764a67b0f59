#!/usr/bin/env python3
"""Side by side: the Rust half-ring bench (crates/bvp/benches/half_ring.rs) and scipy's
solve_bvp on the same problem (half_ring_scipy.py), and the ratio of their times.

For each form (eq6, coupled) and target error (1e-8, 1e-10) it takes the fastest configuration
of each solver whose max error meets the target and prints the ratio scipy / bvp of the median
times per solve. Both errors are measured on the 998 dense off-mesh angles of
data/reference/dodge-public-dense.json: scipy's by half_ring_scipy.py, bvp's by the example
crates/bvp/examples/half_ring_accuracy.rs (the bench's own printed errors are used only for
configurations that example does not cover, and a mismatch of subinterval counts between the two
is reported, since it would mean the bench's options changed).

Rust times are criterion's median estimates (target/criterion/**/new/estimates.json written by
this run, matched to configurations by benchmark.json), so the parsing does not depend on
criterion's console format. Errors are read from the bench's `work-precision FORM k=.. tol=..
... max_error=..` lines, whatever other fields they carry.

Run (from anywhere in the repository): python3 benches/peers/compare.py [--filter REGEX]
  --filter  criterion filter for the Rust bench (default: k = 6 and 7 of the half_ring group)
Needs cargo, numpy and scipy. Takes about 2-4 minutes.
"""
import argparse
import glob
import json
import os
import re
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TARGETS = (1e-8, 1e-10)


def run_rust(filter_regex):
    meta = json.loads(subprocess.check_output(
        ["cargo", "metadata", "--format-version", "1", "--no-deps"], cwd=ROOT))
    criterion_dir = os.path.join(meta["target_directory"], "criterion")
    start = time.time()
    cmd = ["cargo", "bench", "-p", "ringstiff-bvp", "--bench", "half_ring", "--",
           "--warm-up-time", "1", "--measurement-time", "3", filter_regex]
    print("$ " + " ".join(cmd), file=sys.stderr)
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"cargo bench failed:\n{out.stderr[-3000:]}")
    errors = {}
    for line in out.stdout.splitlines():
        m = re.match(r"\s*work-precision\s+(\S+)\s+(.*)", line)
        if not m:
            continue
        fields = dict(re.findall(r"(\w+)=(\S+)", m.group(2)))
        try:
            key = (m.group(1), int(fields["k"]), float(fields["tol"]))
            errors[key] = (float(fields["max_error"]), fields.get("intervals", "?"))
        except (KeyError, ValueError):
            continue
    times = {}
    for est in glob.glob(os.path.join(criterion_dir, "**", "new", "estimates.json"), recursive=True):
        if os.path.getmtime(est) < start:
            continue  # from an earlier run
        with open(os.path.join(os.path.dirname(est), "benchmark.json")) as f:
            bench = json.load(f)
        if bench.get("group_id") != "half_ring":
            continue  # other groups of the bench (fresh workspaces, dense evaluation, ...)
        m = re.match(r"(\w+?)_k(\d+)$", bench.get("function_id") or "")
        if not m or bench.get("value_str") is None:
            continue
        try:
            key = (m.group(1), int(m.group(2)), float(bench["value_str"]))
        except ValueError:
            continue
        with open(est) as f:
            times[key] = json.load(f)["median"]["point_estimate"] * 1e-9
    dense = dense_errors()
    for key, (err, n) in dense.items():
        if key in errors and errors[key][1] != n:
            print(f"warning: {key}: the bench solves on {errors[key][1]} subintervals, the "
                  f"accuracy example on {n}; using the bench's own error", file=sys.stderr)
        elif key in errors:
            errors[key] = (err, n)
    rows = [dict(form=f, k=k, tol=t, max_error=errors[(f, k, t)][0],
                 intervals=errors[(f, k, t)][1], median_seconds=s)
            for (f, k, t), s in times.items() if (f, k, t) in errors]
    if not rows:
        sys.exit("no Rust measurements matched: check the bench's output format and the filter")
    return rows


def dense_errors():
    """(form, k, tol) -> (max error on the dense grid, intervals) from the accuracy example."""
    cmd = ["cargo", "run", "--release", "-q", "-p", "ringstiff-bvp", "--example", "half_ring_accuracy"]
    out = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit(f"half_ring_accuracy failed:\n{out.stderr[-3000:]}")
    found = {}
    for line in out.stdout.splitlines():
        m = re.match(r"dense-error\s+(\S+)\s+(.*)", line)
        if m:
            fields = dict(re.findall(r"(\w+)=(\S+)", m.group(2)))
            if "max_error" in fields:
                found[(m.group(1), int(fields["k"]), float(fields["tol"]))] = (
                    float(fields["max_error"]), fields["intervals"])
    return found


def run_scipy():
    out = subprocess.run([sys.executable, os.path.join(HERE, "half_ring_scipy.py"), "--json"],
                         capture_output=True, text=True, cwd=ROOT)
    if out.returncode != 0:
        sys.exit(f"half_ring_scipy.py failed:\n{out.stderr[-3000:]}")
    line = [l for l in out.stdout.splitlines() if l.startswith("JSON ")][-1]
    return json.loads(line[5:])


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--filter", default=r"half_ring/(eq6|coupled)_k[67]/")
    args = ap.parse_args()
    rust = run_rust(args.filter)
    scipy = run_scipy()
    cpu = "unknown"
    try:
        for l in subprocess.check_output(["lscpu"], text=True).splitlines():
            if l.startswith("Model name"):
                cpu = l.split(":", 1)[1].strip()
    except (OSError, subprocess.CalledProcessError):
        pass
    print(f"machine: {cpu}, {os.cpu_count()} cores")
    print(f"{'form':<8} {'target':>7} | {'bvp config':<22} {'max err':>8} {'median':>10} | "
          f"{'scipy config':<20} {'max err':>8} {'median':>10} | scipy/bvp")
    for form in ("eq6", "coupled"):
        for target in TARGETS:
            r = [x for x in rust if x["form"] == form and x["max_error"] <= target]
            s = [x for x in scipy if x["form"] == form and x["target"] == target]
            rb = min(r, key=lambda x: x["median_seconds"]) if r else None
            sb = s[0] if s else None
            rtxt = (f"k={rb['k']} tol={rb['tol']:.0e} n={rb['intervals']}", f"{rb['max_error']:.1e}",
                    f"{1e6 * rb['median_seconds']:.0f} us") if rb else ("not reached", "-", "-")
            stxt = (f"tol={sb['tol']:.0e} nodes={sb['nodes']}", f"{sb['max_error']:.1e}",
                    f"{1e6 * sb['median_seconds']:.0f} us") if sb else ("not reached", "-", "-")
            ratio = f"{sb['median_seconds'] / rb['median_seconds']:.0f}x" if rb and sb else "-"
            print(f"{form:<8} {target:>7.0e} | {rtxt[0]:<22} {rtxt[1]:>8} {rtxt[2]:>10} | "
                  f"{stxt[0]:<20} {stxt[1]:>8} {stxt[2]:>10} | {ratio}")


if __name__ == "__main__":
    main()
