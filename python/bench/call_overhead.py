#!/usr/bin/env python3
"""The Python module's cost per batch over the C++ library's (docs/python.md).

The same episodes both ways, on one thread: `ubot bench` times a batch of
worm-8 wave episodes in C++ (ubot::runEpisodes) and prints its genes;
Oracle.evaluate then runs those genes from Python. The difference is what
the bindings add per batch (gene checks, the records, NumPy arrays, the GIL).
A one-step episode of one robot shows the fixed cost of a call.

    PYTHONPATH=build/python python3 python/bench/call_overhead.py [--repetitions 21]
"""
import argparse
import json
import os
import statistics
import subprocess
import time

import numpy as np

import ubot


def timed(call, repetitions):
    call()  # warm: first-touch memory, oneTBB's threads
    walls = []
    for _ in range(repetitions):
        t0 = time.perf_counter()
        call()
        walls.append(time.perf_counter() - t0)
    return statistics.median(walls)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cli", default=os.environ.get("UBOT_CLI", os.path.join(here, "../../build/tools/ubot")))
    parser.add_argument("--robot", default="worm-8")
    parser.add_argument("--controller", default="wave")
    parser.add_argument("--batch", type=int, default=20)
    parser.add_argument("--seconds", type=float, default=1.0)
    parser.add_argument("--repetitions", type=int, default=21)
    args = parser.parse_args()

    bench = json.loads(subprocess.run(
        [args.cli, "bench", "--robot", args.robot, "--controller", args.controller, "--batch", str(args.batch),
         "--threads", "1", "--seconds", str(args.seconds), "--repetitions", str(args.repetitions), "--json"],
        check=True, capture_output=True, text=True).stdout)
    ours = bench["engines"]["ours"]
    cpp = statistics.median(ours["wall_seconds"])
    genes = np.array(bench["genes"])

    oracle = ubot.Oracle(args.robot, controller=args.controller, seconds=args.seconds)
    r = oracle.evaluate(genes, threads=1)
    if not np.array_equal(r.distance, np.array(ours["distances_m"])):
        raise SystemExit("the Python episodes differ from ubot bench's: not the same run")
    py = timed(lambda: oracle.evaluate(genes, threads=1), args.repetitions)
    one_step = ubot.Oracle(args.robot, controller=args.controller, seconds=oracle.dt)
    call = timed(lambda: one_step.evaluate(genes[0], threads=1), 10 * args.repetitions)

    print(f"{args.batch} x {args.robot} {args.controller}, {args.seconds:g} s episodes, 1 thread, "
          f"median of {args.repetitions}:")
    print(f"  C++ (ubot bench)        {cpp * 1e3:9.3f} ms per batch")
    print(f"  Python (Oracle.evaluate){py * 1e3:9.3f} ms per batch")
    print(f"  Python over C++         {(py - cpp) * 1e3:9.3f} ms ({100 * (py - cpp) / cpp:+.2f} %)")
    print(f"  one robot, one step     {call * 1e6:9.1f} us per call (Python)")


if __name__ == "__main__":
    main()
