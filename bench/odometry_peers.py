#!/usr/bin/env python3
"""Scan-to-map odometry against its peers, on the same scans.

Runs esoc-lam (`map --engine hash`, no tuning flag), KISS-ICP and small_gicp
on one sequence folder (velodyne/*.bin or scans/*.pcd) from its scans alone,
each single-threaded, times every scan's registration, and scores every
trajectory with the project's evaluator (`esoc-lam evaluate --trajectory`).
evo, when installed, scores the same trajectories as a cross-check of the
evaluator's ATE. A peer that is not installed (no PyPI here) is a row that
says so. Prints a Markdown table; bench/run-peers.sh installs the peers.

  bench/odometry_peers.py SEQ --gt POSES [--esoc-lam build/host/esoc-lam]
"""
import argparse
import json
import os
import pathlib
import statistics
import struct
import subprocess
import sys
import tempfile
import time


def read_bin(path):
    data = path.read_bytes()
    return [struct.unpack_from("3f", data, 16 * i) for i in range(len(data) // 16)]


def read_pcd(path):
    """x, y, z of a PCD file: ascii or binary, float fields (PCL's padding ignored)."""
    data = path.read_bytes()
    start = data.index(b"DATA")
    end = data.index(b"\n", start) + 1
    header = {}
    for line in data[:start].decode("ascii", "replace").splitlines():
        words = line.split()
        if words and not line.startswith("#"):
            header[words[0]] = words[1:]
    fields, sizes = header["FIELDS"], [int(s) for s in header["SIZE"]]
    count = int(header["POINTS"][0])
    kind = data[start:end].split()[1].decode()
    axes = [fields.index(a) for a in "xyz"]
    if kind == "ascii":
        rows = data[end:].decode().split("\n")[:count]
        return [tuple(float(r.split()[a]) for a in axes) for r in rows if r.strip()]
    if kind != "binary":
        raise SystemExit(f"{path}: DATA {kind}: this script reads ascii and binary PCD only")
    step, offsets = sum(sizes), [sum(sizes[:k]) for k in range(len(sizes))]
    return [tuple(struct.unpack_from("f", data, end + i * step + offsets[a])[0] for a in axes) for i in range(count)]


def scans_of(folder):
    for sub, ext, reader in (("velodyne", ".bin", read_bin), ("scans", ".pcd", read_pcd), (".", ".pcd", read_pcd)):
        files = sorted((folder / sub).glob("*" + ext))
        if files:
            return [(f, reader) for f in files]
    raise SystemExit(f"{folder}: no velodyne/*.bin or scans/*.pcd")


def write_kitti(path, poses):
    with open(path, "w") as out:
        for T in poses:
            out.write(" ".join(f"{T[r][c]:.9g}" for r in range(3) for c in range(4)) + "\n")


def score(lam, trajectory, gt):
    with tempfile.TemporaryDirectory() as work:
        q = os.path.join(work, "q.json")
        subprocess.run([lam, "evaluate", "--trajectory", trajectory, "--gt-poses", gt, "--out", q], check=True,
                       stdout=subprocess.DEVNULL)
        t = json.load(open(q))["trajectory"]
    per_10m = [r["translation_pct"] for r in t["relative"] if r["length_m"] == 10]
    return t["ate_aligned_m"], per_10m[0] if per_10m else float("nan")


def evo_ate(trajectory, gt):
    try:
        from evo.core import metrics
        from evo.tools import file_interface
    except ImportError:
        return None
    est = file_interface.read_kitti_poses_file(trajectory)
    ref = file_interface.read_kitti_poses_file(gt)
    ref.reduce_to_ids(range(est.num_poses))
    est.align(ref, correct_scale=False)
    ape = metrics.APE(metrics.PoseRelation.translation_part)
    ape.process_data((ref, est))
    return ape.get_statistic(metrics.StatisticsType.rmse)


def run_esoc(lam, folder, work):
    trajectory, report = os.path.join(work, "esoc.txt"), os.path.join(work, "esoc.json")
    seq = os.path.join(work, "seq")  # the scans without a pose file: from the scans alone
    os.makedirs(seq)
    for name in ("velodyne", "scans"):
        if (folder / name).is_dir():
            os.symlink((folder / name).resolve(), os.path.join(seq, name))
    if (folder / "times.txt").exists():
        os.symlink((folder / "times.txt").resolve(), os.path.join(seq, "times.txt"))
    subprocess.run([lam, "map", "--engine", "hash", "--backend", "reference", "--input", seq,
                    "--out", os.path.join(work, "esoc.pcd"), "--trajectory", trajectory, "--report", report],
                   check=True, stdout=subprocess.DEVNULL)
    latency = [s["latency_ms"] for s in json.load(open(report))["scans"] if "latency_ms" in s]
    return trajectory, latency


def run_kiss_icp(scans, work):
    import numpy as np
    from kiss_icp.config import load_config
    from kiss_icp.kiss_icp import KissICP
    config = load_config(None)  # its defaults: 100 m, 1 m voxels, adaptive threshold
    config.registration.max_num_threads = 1
    config.data.deskew = False  # keyframes and simulated scans carry no point times
    odometry = KissICP(config)
    poses, latency = [], []
    for path, reader in scans:
        frame = np.asarray(reader(path), dtype=np.float64)
        t0 = time.perf_counter()
        odometry.register_frame(frame, np.array([]))
        latency.append(1e3 * (time.perf_counter() - t0))
        poses.append(odometry.last_pose.copy())
    trajectory = os.path.join(work, "kiss_icp.txt")
    write_kitti(trajectory, poses)  # in the first scan's frame, as esoc-lam's from the scans alone
    return trajectory, latency


def run_small_gicp(scans, work):
    import numpy as np
    import small_gicp
    # Its odometry example: GICP against a Gaussian voxel map of 1 m, scans
    # downsampled at 0.25 m, the last motion as the guess.
    voxelmap = small_gicp.GaussianVoxelMap(1.0)
    voxelmap.set_lru(horizon=100, clear_cycle=10)
    T_world, T_step = np.identity(4), np.identity(4)
    poses, latency = [], []
    for path, reader in scans:
        points = np.asarray(reader(path), dtype=np.float64)
        t0 = time.perf_counter()
        cloud, _ = small_gicp.preprocess_points(points, 0.25, num_threads=1)
        if voxelmap.size() > 0:
            result = small_gicp.align(voxelmap, cloud, T_world @ T_step, max_correspondence_distance=1.0, num_threads=1)
            T_step = np.linalg.inv(T_world) @ result.T_target_source
            T_world = result.T_target_source
        voxelmap.insert(cloud, T_world)
        latency.append(1e3 * (time.perf_counter() - t0))
        poses.append(T_world.copy())
    trajectory = os.path.join(work, "small_gicp.txt")
    write_kitti(trajectory, poses)
    return trajectory, latency


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sequence", type=pathlib.Path)
    parser.add_argument("--gt", required=True, help="the truth, KITTI layout, line k for scan k")
    parser.add_argument("--esoc-lam", default="build/host/esoc-lam")
    args = parser.parse_args()
    scans = scans_of(args.sequence)
    print(f"{args.sequence}: {len(scans)} scans from the scans alone, each method single-threaded\n")
    print("| method | median ms per scan | mean ms per scan | ATE aligned (m) | per 10 m | evo ATE (m) |")
    print("|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as work:
        runs = [("esoc-lam, `--engine hash`, reference", lambda: run_esoc(args.esoc_lam, args.sequence, work)),
                ("KISS-ICP, its defaults", lambda: run_kiss_icp(scans, work)),
                ("small_gicp, its odometry example", lambda: run_small_gicp(scans, work))]
        for name, run in runs:
            try:
                trajectory, latency = run()
            except ImportError as e:
                print(f"| {name} | not installed ({e.name}) | | | | |")
                continue
            ate, per_10m = score(args.esoc_lam, trajectory, args.gt)
            cross = evo_ate(trajectory, args.gt)
            print(f"| {name} | {statistics.median(latency):.2f} | {statistics.mean(latency):.2f} | {ate:.3f} | "
                  f"{per_10m:.2f} % | {'not installed' if cross is None else f'{cross:.3f}'} |")


if __name__ == "__main__":
    sys.exit(main())
