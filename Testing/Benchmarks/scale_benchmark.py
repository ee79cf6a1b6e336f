#!/usr/bin/env python3
"""Benchmark of the streamed segmentation on large synthetic animations (issue 10).

    scale_benchmark.py --data DIR [--animseg PATH] [--sizes 100000x100 1000000x100 ...]
                       [--methods default faithful] [--json FILE] [-- EXTRA ARGS]

For each size VxP it writes the synthetic animation of about V vertices and P poses with
`animseg synth` into DIR/vV_pP (kept and reused: 1.2 GB for a million vertices and 100 poses,
6 GB for 500), runs `animseg segment --stream` on it with each method and prints, per run, the
time per pose of the per-pose stages, the time of the last stage (motion merge or cleaning), of
the reading and of the whole run, and the peak memory of the process (VmHWM), then the growth of
the cost in vertices and in poses between sizes that differ in one of them. A program, not a
test: it never fails because the machine is slow. EXTRA ARGS go to every `animseg segment` run.
"""

import argparse
import json
import os
import pathlib
import subprocess
import sys
import time


def parse_size(text):
    vertices, poses = text.lower().split("x")
    return int(vertices), int(poses)


def synthesize(animseg, folder, vertices, poses):
    if (folder / "series.pvd").exists():
        return 0.0
    start = time.perf_counter()
    subprocess.run([str(animseg), "synth", "--vertices", str(vertices), "--poses", str(poses),
                    "--output", str(folder), "--quiet"], check=True)
    return time.perf_counter() - start


def segment(animseg, folder, method, extra):
    report = folder.parent / f"{folder.name}-{method}.json"
    command = [str(animseg), "segment", str(folder), "--stream", "--method", method,
               "--output", str(folder.parent / f"{folder.name}-{method}"), "--json",
               str(report), "--quiet", *extra]
    start = time.perf_counter()
    result = subprocess.run(command, capture_output=True, text=True)
    wall = time.perf_counter() - start
    if result.returncode != 0:
        raise RuntimeError(f"{' '.join(command)} failed: {result.stderr.strip()}")
    figures = json.loads(report.read_text())
    figures["wall_seconds"] = wall
    return figures


def vertex_count(folder):
    """The synthetic animation's true vertex count (the nearest mesh to the request)."""
    import xml.etree.ElementTree as tree
    with open(folder / "rest.vtp", "rb") as stream:
        head = stream.read(4096).decode("latin-1")
    start = head.index("<Piece")
    return int(tree.fromstring(head[start:head.index(">", start)] + "/>").get("NumberOfPoints"))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--animseg", default=os.environ.get("ANIMSEG_EXECUTABLE", "animseg"))
    parser.add_argument("--data", required=True, type=pathlib.Path,
                        help="folder for the generated animations and the results")
    parser.add_argument("--sizes", nargs="+", default=["100000x100", "1000000x100"])
    parser.add_argument("--methods", nargs="+", default=["default", "faithful"])
    parser.add_argument("--json", type=pathlib.Path, help="also write the figures here")
    arguments, extra = parser.parse_known_args()
    extra = [e for e in extra if e != "--"]
    arguments.data.mkdir(parents=True, exist_ok=True)

    rows = []
    for size in arguments.sizes:
        vertices, poses = parse_size(size)
        folder = arguments.data / f"v{vertices}_p{poses}"
        made = synthesize(arguments.animseg, folder, vertices, poses)
        if made:
            print(f"wrote {folder} in {made:.1f} s", file=sys.stderr)
        for method in arguments.methods:
            figures = segment(arguments.animseg, folder, method, extra)
            figures.update(size=size, vertices=vertex_count(folder), method=method)
            rows.append(figures)
            print(f"{size} {method}: {figures['wall_seconds']:.1f} s", file=sys.stderr)

    print(table(rows))
    print()
    print(growth(rows))
    if arguments.json:
        arguments.json.write_text(json.dumps(rows, indent=1) + "\n")


def table(rows):
    """Per run: the per-pose stages per pose, the reading of the first pass, the later passes
    (default method: fit statistics and trajectories, reading included), the last stage (trees,
    cuts and refinement, or cleaning), the whole run and the peak memory."""
    lines = ["| vertices | poses | method | over-segments | per pose (ms) | reading, pass 1 (s) "
             "| later passes (s) | last stage (s) | whole run (s) | peak memory (MiB) |",
             "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|"]
    for r in rows:
        later = r.get("later_passes_seconds", 0.0)
        reading = (r["segmentation_seconds"] - r["pose_stage_seconds"] - later
                   - r["final_stage_seconds"])
        lines.append(f"| {r['vertices']} | {r['poses']} | {r['method']} | {r['over_segments']} "
                     f"| {1000 * r['pose_stage_seconds'] / r['poses']:.0f} | {reading:.1f} "
                     f"| {later:.1f} | {r['final_stage_seconds']:.1f} | {r['wall_seconds']:.1f} "
                     f"| {r['peak_memory_mib']:.0f} |")
    return "\n".join(lines)


def growth(rows):
    """Pairs of runs of one method that differ in exactly one of vertices and poses."""
    lines = ["| method | growth | factor | per-pose stages | last stage | whole run | peak memory |",
             "|---|---|---:|---:|---:|---:|---:|"]
    for a in rows:
        for b in rows:
            if a["method"] != b["method"] or a is b:
                continue
            same_poses = a["poses"] == b["poses"] and b["vertices"] > a["vertices"]
            same_vertices = a["vertices"] == b["vertices"] and b["poses"] > a["poses"]
            if not (same_poses or same_vertices):
                continue
            what = "vertices" if same_poses else "poses"

            def ratio(key):
                return b[key] / a[key] if a[key] > 0 else float("nan")
            lines.append(f"| {a['method']} | {what} | ×{b[what] / a[what]:.1f} "
                         f"| ×{ratio('pose_stage_seconds'):.1f} "
                         f"| ×{ratio('final_stage_seconds'):.1f} | ×{ratio('wall_seconds'):.1f} "
                         f"| ×{ratio('peak_memory_mib'):.1f} |")
    return "\n".join(lines)


if __name__ == "__main__":
    main()
