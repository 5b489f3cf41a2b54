#!/usr/bin/env python3
"""Regenerates the rosbag2 fixtures in this folder with writers esoc-lam did
not write: `rosbags` (its CDR serializer, its sqlite3 and MCAP storages) and
`mcap` (its chunked writer, zstd and lz4), both in scripts/python-tools.sh's
venv:

    scripts/python-tools.sh && .venv-tools/bin/python3 tests/data/rosbag2/make.py build/host/esoc-lam

One simulated drive (seq/: `esoc-lam simulate --scans 8 --seed 4`, every
24th point kept) as each kind of recording: PointCloud2 on /rslidar_points
(intensity, x, y, z, ring, padded to 24 bytes a point; frame rslidar),
Odometry on /odom at each cloud's stamp (child base_link), the LiDAR's mount
base_link -> rslidar on /tf_static (on /tf in lz4.mcap). Stamps are the
sequence's times plus 1000 s, as esoc-write-bag stamps a ROS 1 bag. It
also writes the seeds of the fuzz targets fuzz_mcap and fuzz_cdr_message
(tests/fuzz/seeds/), from the first two scans' first four points.
"""
import math
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml
from mcap.writer import CompressionType, Writer as McapWriter
from rosbags.rosbag2 import StoragePlugin, Writer as Rosbag2Writer
from rosbags.typesys import Stores, get_typestore

HERE = Path(__file__).resolve().parent
TS = get_typestore(Stores.ROS2_HUMBLE)
T = TS.types
MOUNT_T = (0.12, -0.03, 0.35)  # base_link -> rslidar: this translation, pitched 0.02 rad
MOUNT_PITCH = 0.02
CLOUD, ODOM, TF_STATIC, TF = "/rslidar_points", "/odom", "/tf_static", "/tf"
CLOUD_TYPE, ODOM_TYPE, TF_TYPE = "sensor_msgs/msg/PointCloud2", "nav_msgs/msg/Odometry", "tf2_msgs/msg/TFMessage"
POINT_STEP = 24


def simulate(esoc_lam):
    seq = HERE / "seq"
    shutil.rmtree(seq, ignore_errors=True)
    subprocess.run([esoc_lam, "simulate", "--out", str(seq), "--scans", "8", "--seed", "4"], check=True,
                   stdout=subprocess.DEVNULL)
    for bin_path in sorted((seq / "velodyne").glob("*.bin")):
        points = np.fromfile(bin_path, dtype="<f4").reshape(-1, 4)
        points[::24].tofile(bin_path)
    return seq


def pose_matrix(line):
    m = np.eye(4)
    m[:3, :4] = np.array([float(v) for v in line.split()]).reshape(3, 4)
    return m


def quaternion(r):
    """x, y, z, w of a rotation matrix (Shepperd: from its largest diagonal
    term, so that no component is the square root of a rounding error)."""
    trace = r[0, 0] + r[1, 1] + r[2, 2]
    if trace > 0:
        s = 2 * math.sqrt(1 + trace)
        return (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s, s / 4
    i = max(range(3), key=lambda k: r[k, k])
    j, k = (i + 1) % 3, (i + 2) % 3
    s = 2 * math.sqrt(1 + r[i, i] - r[j, j] - r[k, k])
    q = [0.0, 0.0, 0.0]
    q[i] = s / 4
    q[j] = (r[j, i] + r[i, j]) / s
    q[k] = (r[k, i] + r[i, k]) / s
    return q[0], q[1], q[2], (r[k, j] - r[j, k]) / s


def mount():
    c, s = math.cos(MOUNT_PITCH), math.sin(MOUNT_PITCH)
    m = np.eye(4)
    m[:3, :3] = [[c, 0, s], [0, 1, 0], [-s, 0, c]]
    m[:3, 3] = MOUNT_T
    return m


def stamp(t):
    ns = int(round((1000 + t) * 1e9))
    return T["builtin_interfaces/msg/Time"](sec=ns // 10**9, nanosec=ns % 10**9), ns


def header(t, frame):
    return T["std_msgs/msg/Header"](stamp=stamp(t)[0], frame_id=frame)


def cloud_message(xyz, t, big_endian):
    n = len(xyz)
    order = ">" if big_endian else "<"
    dt = np.dtype({"names": ["intensity", "x", "y", "z", "ring"],
                   "formats": [order + "f4"] * 4 + [order + "u2"],
                   "offsets": [0, 4, 8, 12, 16], "itemsize": POINT_STEP})
    rows = np.zeros(n, dtype=dt)
    rows["x"], rows["y"], rows["z"] = xyz[:, 0], xyz[:, 1], xyz[:, 2]
    rows["intensity"] = np.arange(n) % 100
    rows["ring"] = np.arange(n) % 16
    field = T["sensor_msgs/msg/PointField"]
    fields = [field(name=name, offset=off, datatype=dtype, count=1)
              for name, off, dtype in (("intensity", 0, 7), ("x", 4, 7), ("y", 8, 7), ("z", 12, 7), ("ring", 16, 4))]
    return T[CLOUD_TYPE](header=header(t, "rslidar"), height=1, width=n, fields=fields, is_bigendian=big_endian,
                         point_step=POINT_STEP, row_step=POINT_STEP * n,
                         data=np.frombuffer(rows.tobytes(), dtype=np.uint8), is_dense=True)


def pose_values(m):
    g = T
    x, y, z, w = quaternion(m[:3, :3])
    return (g["geometry_msgs/msg/Point"](x=m[0, 3], y=m[1, 3], z=m[2, 3]),
            g["geometry_msgs/msg/Quaternion"](x=x, y=y, z=z, w=w))


def odometry_message(base, t):
    g = T
    position, orientation = pose_values(base)
    zero3 = g["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0)
    return T[ODOM_TYPE](
        header=header(t, "odom"), child_frame_id="base_link",
        pose=g["geometry_msgs/msg/PoseWithCovariance"](pose=g["geometry_msgs/msg/Pose"](position=position,
                                                                                         orientation=orientation),
                                                       covariance=np.zeros(36)),
        twist=g["geometry_msgs/msg/TwistWithCovariance"](twist=g["geometry_msgs/msg/Twist"](linear=zero3,
                                                                                           angular=zero3),
                                                         covariance=np.zeros(36)))


def tf_message(t):
    g = T
    position, rotation = pose_values(mount())
    transform = g["geometry_msgs/msg/Transform"](
        translation=g["geometry_msgs/msg/Vector3"](x=position.x, y=position.y, z=position.z), rotation=rotation)
    return T[TF_TYPE](transforms=[g["geometry_msgs/msg/TransformStamped"](
        header=header(t, "base_link"), child_frame_id="rslidar", transform=transform)])


def messages(seq, big_endian=False, tf_topic=TF_STATIC):
    """(topic, type, log time ns, CDR bytes) of the whole drive, in time order."""
    times = [float(v) for v in (seq / "times.txt").read_text().split()]
    poses = [pose_matrix(line) for line in (seq / "poses.txt").read_text().splitlines() if line.strip()]
    bins = sorted((seq / "velodyne").glob("*.bin"))
    little = not big_endian
    out = [(tf_topic, TF_TYPE, stamp(times[0])[1] - 1000,
            TS.serialize_cdr(tf_message(times[0]), TF_TYPE, little_endian=little))]
    base_from_lidar = np.linalg.inv(mount())
    for t, pose, path in zip(times, poses, bins):
        xyz = np.fromfile(path, dtype="<f4").reshape(-1, 4)[:, :3]
        ns = stamp(t)[1]
        out.append((ODOM, ODOM_TYPE, ns, TS.serialize_cdr(odometry_message(pose @ base_from_lidar, t), ODOM_TYPE,
                                                          little_endian=little)))
        out.append((CLOUD, CLOUD_TYPE, ns + 1, TS.serialize_cdr(cloud_message(xyz, t, big_endian), CLOUD_TYPE,
                                                                little_endian=little)))
    return out


def write_rosbags(path, msgs, storage):
    shutil.rmtree(path, ignore_errors=True)
    with Rosbag2Writer(path, version=8, storage_plugin=storage) as w:
        conns = {}
        for topic, msgtype, ns, data in msgs:
            if topic not in conns:
                conns[topic] = w.add_connection(topic, msgtype, typestore=TS)
            w.write(conns[topic], ns, bytes(data))


def write_mcap(path, msgs, compression, chunked=True, chunk_size=1 << 20):
    with open(path, "wb") as f:
        w = McapWriter(f, chunk_size=chunk_size, compression=compression, use_chunking=chunked,
                       enable_data_crcs=True)
        w.start(profile="ros2", library="mcap python (tests/data/rosbag2/make.py)")
        channels = {}
        for i, (topic, msgtype, ns, data) in enumerate(msgs):
            if topic not in channels:
                text, _ = TS.generate_msgdef(msgtype, ros_version=2)
                schema = w.register_schema(name=msgtype, encoding="ros2msg", data=text.encode())
                channels[topic] = w.register_channel(topic=topic, message_encoding="cdr", schema_id=schema)
            w.add_message(channel_id=channels[topic], log_time=ns, publish_time=ns, sequence=i, data=bytes(data))
        w.finish()


def cut_at_data_end(path):
    """The file as a recorder killed after its last chunk leaves it: no
    Data End, summary or footer."""
    blob = Path(path).read_bytes()
    summary_start = int.from_bytes(blob[-8 - 20:-8 - 12], "little")
    data_end = summary_start - 13
    assert blob[data_end] == 0x0F, "expected the Data End record before the summary"
    Path(path).write_bytes(blob[:data_end])


def write_split(path, msgs):
    """Two MCAP files and the metadata.yaml that lists them, as
    `ros2 bag record --max-bag-size` leaves them."""
    shutil.rmtree(path, ignore_errors=True)
    path.mkdir()
    half = len(msgs) // 2
    names = ["split_0.mcap", "split_1.mcap"]
    for name, part in zip(names, (msgs[:half], msgs[half:])):
        write_mcap(path / name, part, CompressionType.ZSTD)
    counts = {}
    for topic, msgtype, _, _ in msgs:
        counts.setdefault((topic, msgtype), 0)
        counts[(topic, msgtype)] += 1
    info = {"rosbag2_bagfile_information": {
        "version": 5, "storage_identifier": "mcap",
        "duration": {"nanoseconds": msgs[-1][2] - msgs[0][2]},
        "starting_time": {"nanoseconds_since_epoch": msgs[0][2]},
        "message_count": len(msgs),
        "topics_with_message_count": [
            {"topic_metadata": {"name": topic, "type": msgtype, "serialization_format": "cdr",
                                "offered_qos_profiles": ""}, "message_count": n}
            for (topic, msgtype), n in counts.items()],
        "compression_format": "", "compression_mode": "",
        "relative_file_paths": names,
        "files": [{"path": name} for name in names]}}
    (path / "metadata.yaml").write_text(yaml.safe_dump(info, sort_keys=False))


def fuzz_seeds(seq):
    """Small inputs for tests/fuzz: MCAP files of two scans of 4 points,
    and each message type's CDR in both byte orders after a byte for its type."""
    root = HERE.parent.parent / "fuzz" / "seeds"
    thin = HERE / "thin"
    shutil.rmtree(thin, ignore_errors=True)
    shutil.copytree(seq, thin)
    for bin_path in sorted((thin / "velodyne").glob("*.bin")):
        np.fromfile(bin_path, dtype="<f4").reshape(-1, 4)[:4].tofile(bin_path)
    for i in range(2, 8):
        (thin / "velodyne" / ("%06d.bin" % i)).unlink()
    for name in ("times.txt", "poses.txt"):
        (thin / name).write_text("\n".join((thin / name).read_text().splitlines()[:2]) + "\n")
    mcap_dir = root / "mcap"
    shutil.rmtree(mcap_dir, ignore_errors=True)
    mcap_dir.mkdir(parents=True)
    msgs = messages(thin)
    for name, compression, chunked in (("zstd", CompressionType.ZSTD, True), ("lz4", CompressionType.LZ4, True),
                                       ("none", CompressionType.NONE, True),
                                       ("unchunked", CompressionType.NONE, False)):
        write_mcap(mcap_dir / (name + ".mcap"), msgs, compression, chunked)
    write_mcap(mcap_dir / "no_summary.mcap", msgs, CompressionType.NONE, chunk_size=256)
    cut_at_data_end(mcap_dir / "no_summary.mcap")
    cdr_dir = root / "cdr_message"
    shutil.rmtree(cdr_dir, ignore_errors=True)
    cdr_dir.mkdir(parents=True)
    kind = {CLOUD_TYPE: 0, ODOM_TYPE: 1, "sensor_msgs/msg/Imu": 2, TF_TYPE: 3}
    for order, big in (("le", False), ("be", True)):
        for topic, msgtype, _, data in messages(thin, big_endian=big)[:3]:
            (cdr_dir / ("%s-%s.bin" % (msgtype.split("/")[-1], order))).write_bytes(bytes([kind[msgtype]]) + bytes(data))
        imu = T["sensor_msgs/msg/Imu"](
            header=header(0.0, "imu"), orientation=T["geometry_msgs/msg/Quaternion"](x=0.0, y=0.0, z=0.0, w=1.0),
            orientation_covariance=np.zeros(9), angular_velocity=T["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=0.0),
            angular_velocity_covariance=np.zeros(9),
            linear_acceleration=T["geometry_msgs/msg/Vector3"](x=0.0, y=0.0, z=9.8),
            linear_acceleration_covariance=np.zeros(9))
        (cdr_dir / ("Imu-%s.bin" % order)).write_bytes(
            bytes([2]) + bytes(TS.serialize_cdr(imu, "sensor_msgs/msg/Imu", little_endian=not big)))
    shutil.rmtree(thin)


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: make.py PATH/TO/esoc-lam")
    seq = simulate(sys.argv[1])
    fuzz_seeds(seq)
    msgs = messages(seq)
    write_rosbags(HERE / "sqlite3", msgs, StoragePlugin.SQLITE3)
    write_rosbags(HERE / "mcap", msgs, StoragePlugin.MCAP)
    write_mcap(HERE / "zstd.mcap", msgs, CompressionType.ZSTD)
    write_mcap(HERE / "lz4.mcap", messages(seq, tf_topic=TF), CompressionType.LZ4, chunk_size=64 << 10)
    write_mcap(HERE / "uncompressed.mcap", msgs, CompressionType.NONE)
    write_mcap(HERE / "unchunked.mcap", msgs, CompressionType.NONE, chunked=False)
    write_mcap(HERE / "big_endian.mcap", messages(seq, big_endian=True), CompressionType.ZSTD)
    write_mcap(HERE / "no_summary.mcap", msgs, CompressionType.ZSTD, chunk_size=64 << 10)
    cut_at_data_end(HERE / "no_summary.mcap")
    write_split(HERE / "split", msgs)


if __name__ == "__main__":
    main()
