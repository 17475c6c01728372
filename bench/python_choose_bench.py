#!/usr/bin/env python3
"""Per-call time of Selector('learned').choose from Python, next to the C++ figure.

The map and the nominal footholds follow bench/selection_bench.cpp (400 x 400
cells of 5 mm, z = 0.02 sin(25 x) cos(19 y) plus 1 mm of noise; 256 nominal
footholds spread over the interior; foot motion (0.2, 0, -1)), with numpy's
generator for the noise and the nominal footholds. Each repeat times `number`
calls cycling through the nominal footholds, from Python and then the same
calls in a C++ loop in the module (Selector._choose_loop); the figures are
the medians over the repeats, and the overhead is the median of the
repeats' differences (robust to the machine's load changing meanwhile). The
Google Benchmark figure of BM_SelectWindowDescriptorModel is printed beside
them when the program is built (median of its repetitions), run on the same
core as the Python measurement (taskset).

usage: python_choose_bench.py [--bench PATH] [--repeats N] [--number N] [--no-cpp]
"""

import argparse
import json
import os
import pathlib
import shutil
import statistics
import subprocess
import sys
import timeit

import numpy as np

import foothold

ROOT = pathlib.Path(__file__).resolve().parents[1]
CPP_BENCHMARK = "BM_SelectWindowDescriptorModel"
# Both measurements run on one core, as scripts/bench runs the C++ ones.
CORE = min(os.sched_getaffinity(0))


def bench_map():
    res = 0.005
    x = res * np.arange(400)
    y = res * np.arange(400)
    noise = np.random.default_rng(5).normal(0.0, 0.001, size=(400, 400))
    heights = 0.02 * np.sin(25.0 * x)[np.newaxis, :] * np.cos(19.0 * y)[:, np.newaxis] + noise
    return foothold.Map(heights, resolution=res)


def nominals():
    rng = np.random.default_rng(3)
    return [tuple(p) for p in rng.uniform(0.1, 1.9, size=(256, 2)).tolist()]


def per_call(repeats, number):
    """Median and best per-call time from Python and of the same calls in C++."""
    m = bench_map()
    selector = foothold.Selector("learned")
    targets = nominals()
    foot_dir = (0.2, 0.0, -1.0)
    state = {"i": 0}

    def one_call():
        i = state["i"]
        selector.choose(m, targets[i], foot_dir)
        state["i"] = (i + 1) & 255

    for _ in range(256):  # warm the workspace and the caches
        one_call()
    python, library = [], []
    # Interleaved, so that a change in the machine's load hits both alike.
    for _ in range(repeats):
        python.append(timeit.timeit(one_call, number=number) / number)
        elapsed, _ = selector._choose_loop(m, np.array(targets), foot_dir, number)
        library.append(elapsed / number)
    overhead = statistics.median(p - c for p, c in zip(python, library))
    return ((statistics.median(python), min(python)),
            (statistics.median(library), min(library)), overhead)


def cpp_per_call(bench):
    command = [str(bench), f"--benchmark_filter={CPP_BENCHMARK}$",
               "--benchmark_repetitions=5", "--benchmark_format=json"]
    if shutil.which("taskset"):
        command = ["taskset", "-c", str(CORE)] + command
    report = json.loads(subprocess.run(command, check=True, capture_output=True, text=True).stdout)
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    runs = [r for r in report["benchmarks"] if r.get("run_type") == "iteration"]
    medians = [r for r in report["benchmarks"] if r.get("aggregate_name") == "median"]
    if not runs or not medians:
        raise RuntimeError(f"no repetitions of {CPP_BENCHMARK} in the benchmark's report")
    median = medians[0]["real_time"] * scale[medians[0]["time_unit"]]
    best = min(r["real_time"] * scale[r["time_unit"]] for r in runs)
    return median, best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--bench", default=ROOT / "build" / "bench" / "foothold_selection_bench",
                        help="the Google Benchmark program (default: build/bench/"
                             "foothold_selection_bench)")
    parser.add_argument("--repeats", type=int, default=101, help="timed repeats (default 101)")
    parser.add_argument("--number", type=int, default=300,
                        help="calls per repeat (default 300)")
    parser.add_argument("--no-cpp", action="store_true", help="skip the C++ benchmark")
    args = parser.parse_args()
    os.sched_setaffinity(0, {CORE})

    (median, best), (library, library_best), overhead = per_call(args.repeats, args.number)
    calls = f"{args.repeats} x {args.number} calls"
    print(f"Python Selector('learned').choose: median {median * 1e6:.2f} us per call "
          f"(best repeat {best * 1e6:.2f} us; {calls})")
    print(f"the same calls in C++ (FootholdPlanner::choose): median {library * 1e6:.2f} us "
          f"(best {library_best * 1e6:.2f} us)")
    print(f"Python overhead: {overhead * 1e6:+.2f} us per call (median of the repeats' "
          f"differences; best {(best - library_best) * 1e6:+.2f} us)")
    bench = pathlib.Path(args.bench)
    if args.no_cpp:
        return 0
    if not bench.exists():
        print(f"C++ {CPP_BENCHMARK}: {bench} not built (cmake -DFOOTHOLD_BUILD_BENCHMARKS=ON)")
        return 0
    cpp, cpp_best = cpp_per_call(bench)
    print(f"C++ {CPP_BENCHMARK}: median {cpp * 1e6:.2f} us per call "
          f"(best repetition {cpp_best * 1e6:.2f} us; 5 repetitions)")
    print(f"Python over {CPP_BENCHMARK}: median {(median - cpp) * 1e6:+.2f} us per call "
          "(its map and nominal footholds draw other random numbers)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
