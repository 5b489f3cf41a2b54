#!/usr/bin/python3
"""Makes the scans/ of balm_indoor_5m and balm_indoor_15m from the BALM
benchmark scans (see their README.md).

Usage: trim.py KEEP_M OUT_SCANS_DIR SCAN.pcd...
Keeps x, y, z of every point within KEEP_M of the sensor (squared norm in
double: with KEEP_M 0.1 m above a range, every point the pipeline keeps at
that range, computed in float, is kept), in the input's order, as a binary
PCD of three float32 with the input's file name.
"""
import array
import os
import sys

RECORD_FLOATS = 8  # x y z intensity normal_x normal_y normal_z curvature


def trim(path, keep_m):
    data = open(path, "rb").read()
    marker = b"DATA binary\n"
    body = data[data.index(marker) + len(marker):]
    values = array.array("f")
    values.frombytes(body)
    assert len(values) % RECORD_FLOATS == 0, path
    kept = array.array("f")
    for k in range(0, len(values), RECORD_FLOATS):
        x, y, z = values[k], values[k + 1], values[k + 2]
        if x * x + y * y + z * z <= keep_m * keep_m:
            kept.extend((x, y, z))
    n = len(kept) // 3
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
              "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n" % (n, n))
    return header.encode() + kept.tobytes()


def main():
    keep_m, out = float(sys.argv[1]), sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for path in sys.argv[3:]:
        with open(os.path.join(out, os.path.basename(path)), "wb") as f:
            f.write(trim(path, keep_m))


if __name__ == "__main__":
    main()
