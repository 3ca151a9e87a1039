#!/usr/bin/env python3
"""Fuzz.TriageTellsLibhdf5FaultsFromOurs: triage.py sets aside the faults inside libhdf5 and fails
on ours. Each report in triage-reports/ is replayed by a stand-in fuzzer that prints it and exits
1; its name says whose fault it is. A finding that does not fail when replayed is ours too."""
import os
import subprocess
import sys
import tempfile

here = os.path.dirname(os.path.abspath(__file__))
reports = os.path.join(here, "triage-reports")
failures = 0


def triage(report, exit_code):
    with tempfile.TemporaryDirectory() as work:
        fuzzer = os.path.join(work, "fuzz_checkpoint")  # the name the reports give its frames
        with open(fuzzer, "w") as f:
            f.write(f"#!/bin/sh\ncat '{report}'\nexit {exit_code}\n" if report else f"#!/bin/sh\nexit {exit_code}\n")
        os.chmod(fuzzer, 0o755)
        findings = os.path.join(work, "findings")
        os.mkdir(findings)
        open(os.path.join(findings, "checkpoint-crash-0"), "wb").close()
        run = subprocess.run([sys.executable, os.path.join(here, "triage.py"), fuzzer, findings],
                             stderr=subprocess.PIPE, text=True)
        moved = os.path.exists(os.path.join(findings, "libhdf5", "checkpoint-crash-0"))
        return run.returncode, moved, run.stderr.strip()


cases = [(os.path.join(reports, n), 1, n.split("-")[0]) for n in sorted(os.listdir(reports)) if n.endswith(".txt")]
cases.append((None, 0, "ours"))  # does not reproduce
for report, code, owner in cases:
    status, moved, said = triage(report, code)
    expected = (0, True) if owner == "libhdf5" else (1, False)
    ok = (status, moved) == expected and f": {owner}: " in said
    print(f"{'ok' if ok else 'FAILED'}: {os.path.basename(report) if report else 'no report, exit 0'}: {said}")
    failures += not ok
print(f"{len(cases) - failures} passed, {failures} failed")
sys.exit(1 if failures else 0)
