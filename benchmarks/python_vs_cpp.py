#!/usr/bin/env python3
"""The Python module against the same work in C++, side by side: the social field's cost on
160,000 points (an (N, 2) float64 array) and rasterizing a 400 x 400 grid, on the scenario of
benchmarks/python/python_vs_cpp.cpp (five people in a 10 m room). The C++ side is that Google
Benchmark program, built with the module's compiler flags; the ratio Python / C++ of the median
times is the binding's overhead (target: within 1.2x).

    PYTHONPATH=build/dev/python /usr/bin/python3 benchmarks/python_vs_cpp.py \\
        --cpp build/dev/python/python_vs_cpp
"""

import argparse
import json
import statistics
import subprocess
import sys
import time

import numpy as np

try:
    from proxemics import social
except ImportError as _error:  # reported after --help
    IMPORT_ERROR = _error
else:
    IMPORT_ERROR = None


def scenario():
    people = [
        social.Person((2.0, 3.0), facing=0.0, gender="female", relationship=0.2, id="a"),
        social.Person((5.0, 5.0), facing=1.5, gender="male", relationship=0.5, id="b",
                      velocity=(0.3, 0.4)),
        social.Person((7.5, 2.5), facing=3.0, gender="female", relationship=0.8, id="c"),
        social.Person((3.0, 8.0), facing=-1.0, gender="male", relationship=0.3, id="d"),
        social.Person((8.0, 7.5), facing=2.2, gender="male", relationship=0.9, id="e"),
    ]
    field = social.SocialField(people, robot=(0.5, 0.5))
    grid = social.Grid((0.0, 0.0), 0.025, 400, 400)
    xs, ys = np.meshgrid(grid.xs, grid.ys)  # row-major cell centres, as the C++ side
    points = np.column_stack([xs.ravel(), ys.ravel()])
    return field, grid, points


def median_seconds(call, repeats, min_time):
    """The median over `repeats` samples (each the mean time of several calls; all samples
    together take about `min_time` seconds)."""
    call()
    start, n = time.perf_counter(), 0
    while time.perf_counter() - start < min_time / 10 or n < 1:
        call()
        n += 1
    per_sample = max(1, int(n * 10 / max(1, repeats)))
    samples = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(per_sample):
            call()
        samples.append((time.perf_counter() - t0) / per_sample)
    return statistics.median(samples)


def cpp_times(program, repeats, min_time):
    run = subprocess.run([program, "--benchmark_format=json", f"--benchmark_repetitions={repeats}",
                          f"--benchmark_min_time={min_time}",
                          "--benchmark_report_aggregates_only=true"],
                         capture_output=True, text=True, check=True)
    report = json.loads(run.stdout)
    times = {}
    for b in report["benchmarks"]:
        if b.get("aggregate_name") == "median":
            unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}[b["time_unit"]]
            times[b["run_name"]] = b["real_time"] * unit
    sums = {}
    for line in run.stderr.splitlines():  # "cost_160k: sum 1234.5"
        name, _, value = line.partition(": sum ")
        if value:
            sums[name] = float(value)
    return times, sums


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cpp", required=True, help="the C++ side (python_vs_cpp program)")
    parser.add_argument("--repeats", type=int, default=5,
                        help="samples per side and round (default 5)")
    parser.add_argument("--rounds", type=int, default=5,
                        help="rounds alternating the two sides (default 5)")
    parser.add_argument("--min-time", type=float, default=0.2,
                        help="seconds per C++ repetition (default 0.2)")
    args = parser.parse_args()
    if IMPORT_ERROR is not None:
        sys.exit(f"python_vs_cpp.py: cannot import proxemics ({IMPORT_ERROR}); put the built module on "
                 "PYTHONPATH (build/python, docs/python.md)")
    if args.repeats < 1 or args.rounds < 1 or not args.min_time > 0:
        parser.error("--repeats and --rounds must be >= 1, --min-time > 0")
    field, grid, points = scenario()
    assert points.shape == (160000, 2) and points.flags["C_CONTIGUOUS"]

    costs = field.cost(points)
    raster = field.rasterize(grid)
    cpp, sums = cpp_times(args.cpp, args.repeats, args.min_time)
    # The same numbers as the C++ side (its sums, accumulated in the same order for the cost).
    cost_sum = 0.0
    for v in costs.tolist():
        cost_sum += v
    if cost_sum != sums.get("cost_160k"):
        sys.exit(f"cost sum differs from C++: {cost_sum!r} != {sums.get('cost_160k')!r}")
    if not np.isclose(raster.sum(), sums.get("rasterize_400", np.nan), rtol=1e-12, atol=0):
        sys.exit(f"raster sum differs from C++: {raster.sum()!r} != {sums.get('rasterize_400')!r}")

    rows = [("cost, 160,000 points", lambda: field.cost(points), "BM_cost_160k"),
            ("rasterize, 400 x 400", lambda: field.rasterize(grid), "BM_rasterize_400")]
    # Rounds alternate the two sides, so that a change of the machine's load hits both; each
    # round's ratio compares neighbouring measurements, the median over rounds is reported.
    py_times = {name: [] for _, _, name in rows}
    cpp_all = {name: [cpp[name]] for _, _, name in rows}
    ratios = {name: [] for _, _, name in rows}
    for k in range(args.rounds):
        if k > 0:
            more, _ = cpp_times(args.cpp, args.repeats, args.min_time)
            for name in cpp_all:
                cpp_all[name].append(more[name])
        for _, call, name in rows:
            py_times[name].append(median_seconds(call, args.repeats, args.min_time))
            ratios[name].append(py_times[name][-1] / cpp_all[name][-1])
    print(f"{'work':24} {'Python [ms]':>12} {'C++ [ms]':>10} {'ratio':>7}  (medians of "
          f"{args.rounds} rounds)")
    worst = 0.0
    for label, _, name in rows:
        ratio = statistics.median(ratios[name])
        worst = max(worst, ratio)
        print(f"{label:24} {statistics.median(py_times[name]) * 1e3:12.3f} "
              f"{statistics.median(cpp_all[name]) * 1e3:10.3f} {ratio:7.3f}")
    print(f"worst ratio {worst:.3f} (target <= 1.2)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
