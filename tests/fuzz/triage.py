#!/usr/bin/env python3
"""Sorts a fuzz run's findings into ours and libhdf5's (tests/run-sanitizers.sh, docs/reliability.md).

    triage.py FUZZER FINDINGS_DIR

Replays every input libFuzzer saved in FINDINGS_DIR (crash-*, leak-*, timeout-*, oom-*) on its
own with FUZZER and reads the report's stack traces. A finding is libhdf5's when, in every stack
of its report, the innermost frame that is not the sanitizer's, libFuzzer's or the C and C++
runtime's (frames in FUZZER itself without a source line are the runtimes linked into it) is
inside libhdf5's shared object: the fault happened in Debian's libhdf5 (1.10.8),
on a corrupted file it should have refused, and no code of ours can prevent it. Anything else is
ours: a frame of our code innermost, a report without a stack, or an input that does not fail
when replayed on its own (a finding that cannot be shown is not waved through).

Our leaks through libhdf5 (a handle left open on an error path) are not sorted as libhdf5's:
the fuzz target aborts, from its own frame, when an HDF5 object is still open after an input.

Prints one line per finding and moves libhdf5's into FINDINGS_DIR/libhdf5/; exits 1 if any
finding is ours, 0 otherwise.
"""
import os
import re
import shutil
import subprocess
import sys

# "#3 0x55d0c0 in FUNCTION LOCATION" or "#3 0x55d0c0 (MODULE+0x12) (BuildId: ...)": the function's
# name comes first where there is one; the location (a source path or a module) is looked for
# anywhere in the frame's text.
FRAME = re.compile(r"^\s*#\d+ 0x[0-9a-f]+ (?:in (?P<function>.*)|(?P<where>.*))$")
# Frames that only carry the fault to where it was made: the sanitizer and fuzzer runtimes
# (statically linked, symbolized to compiler-rt's sources), the dynamic loader, libc, libstdc++.
PASS_THROUGH_FUNCTION = re.compile(r"^(__asan|__interceptor_|__sanitizer|__lsan|__ubsan|___interceptor_|fuzzer::"
                                   r"|__libc_|__GI_|(malloc|calloc|realloc|free)\b|operator new|operator delete)")
PASS_THROUGH_WHERE = re.compile(r"(compiler-rt/lib/|/libc\.so|/libc-|/libstdc\+\+\.so|/libgcc_s\.so|/ld-linux)")
LIBHDF5 = re.compile(r"/libhdf5[^/]*\.so")


def stacks(report):
    """The report's stack traces, each a list of (function, where), innermost first."""
    result, current = [], []
    for line in report.splitlines():
        match = FRAME.match(line)
        if match:
            if line.strip().startswith("#0 ") and current:
                result.append(current)
                current = []
            current.append((match.group("function") or "", line))
        elif current and not line.strip():
            result.append(current)
            current = []
    if current:
        result.append(current)
    return result


def innermost_cause(stack, fuzzer):
    # The runtimes linked into the fuzzer itself (ASan's interceptors, some under the plain names
    # of what they intercept: strdup, memcpy) have no source line there, only the binary and an
    # offset; every frame of our code, built with -g, has its source file and line.
    in_fuzzer = "/" + os.path.basename(fuzzer) + "+0x"
    for function, where in stack:
        if PASS_THROUGH_FUNCTION.match(function) or PASS_THROUGH_WHERE.search(where) or in_fuzzer in where:
            continue
        return function, where
    return None


def classify(fuzzer, finding):
    env = dict(os.environ)
    # Reports to stderr (not to a log_path the caller may have set); the target's own
    # __asan_default_options still apply.
    env["ASAN_OPTIONS"] = "detect_leaks=1:symbolize=1"
    env["UBSAN_OPTIONS"] = "print_stacktrace=1:halt_on_error=1"
    try:
        run = subprocess.run([fuzzer, "-timeout=20", "-rss_limit_mb=2048", finding], env=env,
                             stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120)
        report, code = run.stdout.decode(errors="replace"), run.returncode
    except subprocess.TimeoutExpired as e:
        report, code = (e.stdout or b"").decode(errors="replace"), None
    if code == 0:
        return "ours", "does not fail when replayed on its own"
    causes = [innermost_cause(s, fuzzer) for s in stacks(report)]
    causes = [c for c in causes if c is not None]
    error = next((l.strip() for l in report.splitlines() if "ERROR:" in l or "runtime error:" in l), "no report line")
    if causes and all(LIBHDF5.search(where) for _, where in causes):
        return "libhdf5", f"{error} [innermost: {causes[0][1].strip()}]"
    ours = [where for _, where in causes if not LIBHDF5.search(where)]
    return "ours", f"{error} [innermost: {ours[0].strip() if ours else 'no stack'}]"


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: triage.py FUZZER FINDINGS_DIR")
    fuzzer, findings = sys.argv[1], sys.argv[2]
    names = sorted(n for n in os.listdir(findings)
                   if os.path.isfile(os.path.join(findings, n)) and re.search(r"(crash|leak|timeout|oom)-", n))
    ours = 0
    for name in names:
        path = os.path.join(findings, name)
        owner, why = classify(fuzzer, path)
        print(f"triage: {name}: {owner}: {why}", file=sys.stderr)
        if owner == "libhdf5":
            os.makedirs(os.path.join(findings, "libhdf5"), exist_ok=True)
            shutil.move(path, os.path.join(findings, "libhdf5", name))
        else:
            ours += 1
    sys.exit(1 if ours else 0)


if __name__ == "__main__":
    main()
