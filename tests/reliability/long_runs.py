#!/usr/bin/python3
"""Long-run measurements for docs/reliability.md (not a ctest test: it takes minutes).

  long_runs.py rss TOOLS_DIR WORK STEPS      resident memory of a long 2D SPH run
  long_runs.py snapshots TOOLS_DIR WORK N    a checkpoint of N snapshots: append time, then
                                             solidus-info and --resume on it

The tool's progress lines ("step N, t = ...") say where the run is; at each one the script
reads VmRSS from /proc/<pid>/status and the wall time, and prints one row per 1000 steps.
"""
import os
import re
import subprocess
import sys
import time

STEP = re.compile(r"step (\d+), t = ")


def rss_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    return 0


def follow(cmd, every=1000):
    """Runs cmd, returns rows (step, wall s, RSS KiB) at the first progress line past each multiple of `every`."""
    env = dict(os.environ, OMP_WAIT_POLICY="passive")
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stderr=subprocess.PIPE, text=True, env=env)
    rows, next_mark = [], 0
    for line in p.stderr:
        m = STEP.search(line)
        if not m:
            sys.stderr.write(line)
            continue
        step = int(m.group(1))
        if step >= next_mark:
            rows.append((step, time.monotonic() - t0, rss_kib(p.pid)))
            next_mark = (step // every + 1) * every
    if p.wait() != 0:
        sys.exit(f"{cmd[0]} failed: exit {p.returncode}")
    rows.append(("end", time.monotonic() - t0, None))
    return rows


def sph(tools, *extra):
    return [f"{tools}/solidus-sph/solidus-sph", "--dimension", "2", "--dp", "0.05", "--fluid-block", "0 0 0.4 0.3",
            "--boundary-tank", "0 0 0.4 0.4", "--sound-speed", "20", "--end-time", "1000", "--threads", "1", *extra]


def timed(cmd):
    t0 = time.monotonic()
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=dict(os.environ, OMP_WAIT_POLICY="passive"))
    return time.monotonic() - t0


def main():
    what, tools, work, n = sys.argv[1], sys.argv[2], sys.argv[3], int(sys.argv[4])
    os.makedirs(work, exist_ok=True)
    if what == "rss":
        out = f"{work}/rss.h5"
        rows = follow(sph(tools, "--max-steps", str(n), "--snapshot-every", "10000", "--output", out))
        print("| step | wall [s] | VmRSS [MiB] |\n|---|---|---|")
        for step, wall, rss in rows:
            print(f"| {step} | {wall:.1f} | {'' if rss is None else f'{rss / 1024:.2f}'} |")
    else:
        out = f"{work}/snapshots.h5"
        rows = follow(sph(tools, "--max-steps", str(n), "--snapshot-every", "1", "--output", out))
        print("| snapshots | wall [s] | ms per snapshot since the row before | VmRSS [MiB] |\n|---|---|---|---|")
        last = (0, 0.0)
        for step, wall, rss in rows:
            s = n if step == "end" else step
            per = (wall - last[1]) / (s - last[0]) * 1000 if s > last[0] else 0.0
            print(f"| {s} | {wall:.1f} | {per:.1f} | {'' if rss is None else f'{rss / 1024:.2f}'} |")
            last = (s, wall)
        print(f"file size: {os.path.getsize(out) / 2**20:.1f} MiB")
        print(f"solidus-info: {timed([f'{tools}/solidus-info/solidus-info', out]):.2f} s")
        more = f"{work}/more.h5"
        print(f"--resume to {n + 10} steps: "
              f"{timed(sph(tools, '-q', '--max-steps', str(n + 10), '--snapshot-every', '1', '--resume', out, '--output', more)):.2f} s")


main()
