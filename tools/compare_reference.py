#!/usr/bin/env python3
"""Side-by-side query medians: our `sgrl scen --graph hierarchy` against the GPPC 2013
"subgoal-fast" two-level entry (issue 14), on the same .scen files in the same run.

The reference is built from a source folder you provide (a copy of the folder
classic/2023/2013-subgoal-fast of the public repository gppc-dev/algorithm-archive,
without its .map files); nothing is downloaded and nothing of it is kept. Not part of
`make test`.

  tools/compare_reference.py --reference /tmp/ref-src [--sgrl build/bin/sgrl]
      [--rounds 1] MAP.map [MAP2.map ...]    # each MAP.map is run with MAP.map.scen

Per map it prints: the --baseline binary's median (us, 0 without one), our
ssg_refined median (us), the reference's median time per query
(us, its GetPath as its own driver times it), grid A*'s median (us), the ratios, our
build time (ms), the reference's preprocessing wall time (ms, process start included),
our graph's bytes per cell, the search our build chose and our mismatch count. With
--rounds N, the two programs alternate N times per map and every round is printed.
"""
import argparse
import csv
import glob
import json
import os
import shutil
import statistics
import subprocess
import sys
import tempfile
import time


def build_reference(source, work):
    sources = sorted(glob.glob(os.path.join(source, "*.cpp")))
    if not sources:
        sys.exit(f"--reference {source}: no .cpp files there (give the folder 2013-subgoal-fast)")
    binary = os.path.join(work, "reference")
    print(f"building the reference from {source} ...", file=sys.stderr)
    subprocess.run(["g++", "-O3", "-std=c++17", "-I", source, *sources, "-o", binary], check=True)
    return binary


def run_reference(binary, map_path, scen_path, work):
    run_dir = tempfile.mkdtemp(dir=work)
    os.makedirs(os.path.join(run_dir, "index_data"))
    t0 = time.monotonic()
    subprocess.run([binary, "-pre", os.path.abspath(map_path)], cwd=run_dir, check=True)
    pre_ms = (time.monotonic() - t0) * 1000.0
    subprocess.run([binary, "-run", os.path.abspath(map_path), os.path.abspath(scen_path)], cwd=run_dir, check=True)
    with open(os.path.join(run_dir, "result.csv")) as f:
        rows = list(csv.DictReader(f))
    times_us = [float(r["time_cost"]) / 1000.0 for r in rows]  # nanoseconds
    wrong = sum(1 for r in rows if abs(float(r["path_length"]) - float(r["ref_length"])) > 1e-3)
    shutil.rmtree(run_dir, ignore_errors=True)
    return statistics.median(times_us), pre_ms, wrong


def run_ours(sgrl, map_path, scen_path):
    out = subprocess.run([sgrl, "scen", map_path, scen_path, "--json", "--astar", "--graph", "hierarchy"],
                         capture_output=True, text=True)
    if out.returncode not in (0, 1):
        sys.exit(f"sgrl scen failed on {map_path}:\n{out.stderr}")
    return json.loads(out.stdout)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--reference", required=True, help="folder with the reference's .cpp files")
    parser.add_argument("--sgrl", default="build/bin/sgrl", help="the sgrl binary")
    parser.add_argument("--rounds", type=int, default=1, help="alternate the programs this many times per map")
    parser.add_argument("--baseline", help="another sgrl binary (e.g. before a change) run in the same rounds")
    parser.add_argument("maps", nargs="+", help=".map files, each next to its .map.scen")
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="sgrl-reference-")
    try:
        binary = build_reference(args.reference, work)
        print(f"{'map':<22} {'base_us':>8} {'ours_us':>8} {'ref_us':>8} {'astar_us':>9} {'ref/ours':>8} {'A*/ours':>8} "
              f"{'build_ms':>9} {'ref_pre_ms':>10} {'B/cell':>7} {'search':>15} {'mism':>4} {'ref_wrong':>9}")
        for map_path in args.maps:
            scen_path = map_path + ".scen"
            for _ in range(args.rounds):
                base = run_ours(args.baseline, map_path, scen_path)["ssg_refined"]["median_us"] if args.baseline else 0
                ours = run_ours(args.sgrl, map_path, scen_path)
                ref_us, ref_pre_ms, ref_wrong = run_reference(binary, map_path, scen_path, work)
                us = ours["ssg_refined"]["median_us"]
                astar = ours["astar"]["median_us"]
                print(f"{os.path.basename(map_path):<22} {base:8.1f} {us:8.1f} {ref_us:8.1f} {astar:9.1f} {ref_us / us:8.2f} "
                      f"{astar / us:8.1f} {ours['build_ms']:9.0f} {ref_pre_ms:10.0f} "
                      f"{ours.get('bytes_per_cell', float('nan')):7.1f} {ours.get('search', '-'):>15} "
                      f"{ours['mismatches']:4d} {ref_wrong:9d}", flush=True)
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
