#!/usr/bin/env python3
"""Benchmark of `animseg rig` against dem-bones' rigid-bone SSDR (issue 8).

    rig_benchmark.py [--animseg PATH] [--data DIR] [--repeat N] [--json FILE] [-- EXTRA ARGS]

Runs the whole command (reading, segmentation, rig fit, .glb writing) on horse-gallop at 10/20/30
bones and elephant-gallop at 10/20/27 bones, 2 threads, and prints raw E_RMS and wall/CPU time
next to dem-bones' figures (rigid bones, 4 influences, 2 cores). A program, not a test: it never
fails because the machine is slow. EXTRA ARGS go to every `animseg rig` run.
"""

import argparse
import json
import os
import pathlib
import resource
import statistics
import subprocess
import sys
import tempfile
import time

# animation, input below the data folder, bones, dem-bones E_RMS, dem-bones seconds (range).
CASES = [
    ("horse-gallop", "horse-gallop", 10, 13.72, (5, 12)),
    ("horse-gallop", "horse-gallop", 20, 5.59, (5, 12)),
    ("horse-gallop", "horse-gallop", 30, 4.31, (5, 12)),
    ("elephant-gallop", "elephant-gallop/elephant-gallop.pvd", 10, 8.24, (24, 34)),
    ("elephant-gallop", "elephant-gallop/elephant-gallop.pvd", 20, 4.32, (24, 34)),
    ("elephant-gallop", "elephant-gallop/elephant-gallop.pvd", 27, 2.88, (24, 34)),
]


def children_cpu():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run_case(animseg, path, bones, extra, workdir):
    report = workdir / f"rig-{bones}.json"
    command = [str(animseg), "rig", str(path), "--bones", str(bones), "--threads", "2",
               "--output", str(workdir / f"rig-{bones}.glb"), "--json", str(report), "--quiet",
               *extra]
    cpu = children_cpu()
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    cpu = children_cpu() - cpu
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {result.stderr.strip()}")
    figures = json.loads(report.read_text())
    figures["wall_seconds"] = wall
    figures["cpu_seconds"] = cpu
    return figures


def main():
    here = pathlib.Path(__file__).resolve().parent
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--animseg", default=os.environ.get("ANIMSEG_EXECUTABLE", "animseg"))
    parser.add_argument("--data", default=os.environ.get(
        "ANIMSEG_SHARED_DATA", str(here.parents[2] / "shared" / "data")))
    parser.add_argument("--repeat", type=int, default=1, help="runs per case (median time)")
    parser.add_argument("--json", help="also write the records here")
    parser.add_argument("extra", nargs="*", help="extra arguments of `animseg rig`")
    args = parser.parse_args()
    data = pathlib.Path(args.data)

    print(f"animseg rig benchmark: data {data}, 2 threads, {args.repeat} run(s) per case; "
          f"load average at start {' '.join(f'{x:.2f}' for x in os.getloadavg())}")
    header = (f"{'animation':16} {'bones':>5} {'E_RMS':>7} {'SSDR':>6} {'ratio':>6} "
              f"{'wall s':>7} {'cpu s':>6} {'SSDR s':>7} {'time/SSDR':>10}  verdict")
    print(header)
    records = []
    with tempfile.TemporaryDirectory(prefix="animseg-rig-bench-") as tmp:
        for name, relative, bones, ssdr_erms, ssdr_seconds in CASES:
            path = data / relative
            if not path.exists():
                print(f"{name:16} {bones:5}  skipped: {path} absent")
                continue
            runs = [run_case(args.animseg, path, bones, args.extra, pathlib.Path(tmp))
                    for _ in range(max(1, args.repeat))]
            wall = statistics.median(r["wall_seconds"] for r in runs)
            cpu = statistics.median(r["cpu_seconds"] for r in runs)
            erms = runs[0]["erms"]
            fastest = ssdr_seconds[0]
            quality = erms <= ssdr_erms
            speed = wall <= fastest / 10.0
            verdict = ("met" if quality and speed else
                       "E_RMS met, time missed" if quality else
                       "time met, E_RMS missed" if speed else "missed")
            print(f"{name:16} {bones:5} {erms:7.2f} {ssdr_erms:6.2f} {erms / ssdr_erms:6.2f} "
                  f"{wall:7.2f} {cpu:6.2f} {ssdr_seconds[0]:>3}-{ssdr_seconds[1]:<3} "
                  f"{wall / fastest:10.2f}  {verdict}")
            records.append({"animation": name, "bones": bones, "erms": erms,
                            "scale_free_erms": runs[0]["scale_free_erms"],
                            "ssdr_erms": ssdr_erms, "ssdr_seconds": list(ssdr_seconds),
                            "wall_seconds": wall, "cpu_seconds": cpu,
                            "stage_seconds": runs[0]["stage_seconds"],
                            "read_seconds": runs[0]["read_seconds"],
                            "segmentation_seconds": runs[0]["segmentation_seconds"],
                            "rig_seconds": runs[0]["rig_seconds"],
                            "write_seconds": runs[0]["write_seconds"]})
    print("time/SSDR: our wall time over the fastest dem-bones time; the goal is <= 0.10 "
          f"(load average at end {' '.join(f'{x:.2f}' for x in os.getloadavg())})")
    if args.json:
        pathlib.Path(args.json).write_text(json.dumps(records, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
