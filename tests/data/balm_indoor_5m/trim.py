#!/usr/bin/python3
"""Makes this folder's scans/ from the BALM benchmark scans (see README.md).

Usage: trim.py SOURCE_SCANS_DIR OUT_SCANS_DIR
Keeps x, y, z of every point within 5.1 m of the sensor (squared norm in
double, so every point the pipeline keeps at a range of 5 m or less, computed
in float, is kept), in the input's order, as a binary PCD of three float32.
"""
import array
import glob
import os
import sys

KEEP_M = 5.1
RECORD_FLOATS = 8  # x y z intensity normal_x normal_y normal_z curvature


def trim(path):
    data = open(path, "rb").read()
    marker = b"DATA binary\n"
    body = data[data.index(marker) + len(marker):]
    values = array.array("f")
    values.frombytes(body)
    assert len(values) % RECORD_FLOATS == 0, path
    kept = array.array("f")
    for k in range(0, len(values), RECORD_FLOATS):
        x, y, z = values[k], values[k + 1], values[k + 2]
        if x * x + y * y + z * z <= KEEP_M * KEEP_M:
            kept.extend((x, y, z))
    n = len(kept) // 3
    header = ("# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\n"
              "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH %d\nHEIGHT 1\n"
              "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS %d\nDATA binary\n" % (n, n))
    return header.encode() + kept.tobytes()


def main():
    src, out = sys.argv[1], sys.argv[2]
    os.makedirs(out, exist_ok=True)
    for path in sorted(glob.glob(os.path.join(src, "*.pcd"))):
        with open(os.path.join(out, os.path.basename(path)), "wb") as f:
            f.write(trim(path))


if __name__ == "__main__":
    main()
