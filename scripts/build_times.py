#!/usr/bin/env python3
"""Compile time per module and the slowest files, from a Ninja build's log.

    python3 scripts/build_times.py build/.ninja_log [--top 10]

Sums each compile step's duration (seconds of one core; with -jN they overlap in wall time) by the top-level
folder of its source (base, reach, tests, ...), for a table of where a clean build spends its time. Unity
builds compile a batch of files as one `unity_N_cxx.cxx` step, counted to the folder of its target.
"""
import argparse
import collections
import os
import re


def module_of(output):
    # CMake object paths: DIR/CMakeFiles/TARGET.dir/[Unity/unity_0_cxx.cxx|src/file.cpp].o
    head = output.split("/CMakeFiles/")[0] if "/CMakeFiles/" in output else output
    return head.split("/")[0] if head else "."


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("log", help="a .ninja_log of a clean build")
    ap.add_argument("--top", type=int, default=10, help="how many of the slowest steps to list")
    a = ap.parse_args()
    last = {}
    with open(a.log) as f:
        for line in f:
            if line.startswith("#"):
                continue
            start, end, _, out, _ = line.rstrip("\n").split("\t")
            last[out] = (int(end) - int(start)) / 1000.0  # a rebuilt step: its latest duration
    steps = {o: t for o, t in last.items() if o.endswith(".o")}
    per = collections.Counter()
    for o, t in steps.items():
        per[module_of(o)] += t
    total = sum(per.values())
    print("| module | compile [s] | share |")
    print("| --- | ---: | ---: |")
    for m, t in per.most_common():
        print(f"| {m} | {t:.0f} | {100 * t / total:.0f} % |")
    print(f"| all | {total:.0f} | |")
    print()
    print("| slowest steps | [s] |")
    print("| --- | ---: |")
    for o, t in sorted(steps.items(), key=lambda x: -x[1])[: a.top]:
        name = re.sub(r"CMakeFiles/[^/]+\.dir/", "", o)
        print(f"| `{name}` | {t:.1f} |")


if __name__ == "__main__":
    main()
