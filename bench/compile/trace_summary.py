#!/usr/bin/env python3
"""Sums up a `prism compile --trace FILE` trace: per step, how many spans and
how much thread time they took, and how busy the threads were over the build.

usage: bench/compile/trace_summary.py TRACE.json [--threads N]

A span nested in another on the same thread (a program's "optimize" inside
its "program") is counted under its own name and not again in the busy time.
--threads (default: the threads the trace saw) is the pool's size, for the
share of thread time that was idle.
"""
import argparse
import json
import sys
from collections import defaultdict


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trace")
    parser.add_argument("--threads", type=int)
    args = parser.parse_args()
    with open(args.trace) as f:
        events = [e for e in json.load(f)["traceEvents"] if e.get("ph") == "X"]
    if not events:
        sys.exit("trace_summary: the trace holds no spans")
    start = min(e["ts"] for e in events)
    end = max(e["ts"] + e["dur"] for e in events)
    wall = (end - start) / 1e6
    threads = args.threads or len({e["tid"] for e in events})

    by_name = defaultdict(lambda: [0, 0.0])
    busy = 0.0
    open_until = {}  # per thread: where its current outermost span ends
    for e in sorted(events, key=lambda e: (e["tid"], e["ts"], -e["dur"])):
        by_name[e["name"]][0] += 1
        by_name[e["name"]][1] += e["dur"] / 1e6
        if e["ts"] >= open_until.get(e["tid"], -1):
            busy += e["dur"] / 1e6
            open_until[e["tid"]] = e["ts"] + e["dur"]

    print(f"wall {wall:.3f} s on {threads} threads: busy {busy:.3f} thread-s "
          f"of {wall * threads:.3f} ({100 * busy / (wall * threads):.0f}%)")
    print()
    print("| step | spans | thread time | share of busy |")
    print("|---|---:|---:|---:|")
    for name, (count, seconds) in sorted(by_name.items(), key=lambda item: -item[1][1]):
        print(f"| {name} | {count} | {seconds:.3f} s | {100 * seconds / busy:.0f}% |")


if __name__ == "__main__":
    main()
