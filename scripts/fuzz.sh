#!/usr/bin/env bash
# Runs the fuzz targets (tests/fuzz) for SECONDS each, two at a time (one a
# core), from seed corpora made here from the test data and the simulator,
# with the format dictionaries; prints each target's executions and speed,
# and exits 1 naming the input of any crash (saved in
# BUILD/fuzz/crashes/). Corpora grow in BUILD/fuzz/corpus/TARGET between
# runs. BUILD (default build-asan) is configured with clang, ASan + UBSan
# and -DESOC_FUZZ=ON when it has no fuzz targets yet. RUNS=N runs each
# target for N executions instead of SECONDS; JOBS (default: the cores)
# targets run at a time.
# Usage: [RUNS=N] [JOBS=N] scripts/fuzz.sh [SECONDS] [TARGET ...]   (default 60, all;
# the bag reader's when built with ROS)
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
targets=("$@")
build=${BUILD:-build-asan}
jobs=${JOBS:-$(nproc)}
if [[ -n ${RUNS:-} ]]; then limit=-runs=$RUNS; else limit=-max_total_time=$seconds; fi
if [[ ! -x $build/tests/fuzz/fuzz_pcd ]]; then
  scripts/install-deps.sh clang
  source scripts/sanitizer-build.sh
  CC=clang CXX=clang++ cmake -S . -B "$build" "${sanitizer_build[@]}" > /dev/null
fi
tools=(esoc-lam)
ros=$(cmake --build "$build" --target help | grep -c ' fuzz_bag$' || true)
((ros)) && tools+=(esoc-write-bag)  # for the bag seeds
if [[ ${#targets[@]} -eq 0 ]]; then
  targets=(pcd kitti_bin poses world program_file cloud_layout cli_flags mcap cdr_message)
  ((ros)) && targets+=(bag bag_check ros_message)  # the build has ROS
fi
cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}" "${tools[@]}" > "$build/fuzz-build.log" 2>&1 ||
  { tail -30 "$build/fuzz-build.log"; exit 1; }
work=$build/fuzz
mkdir -p "$work/crashes"

# Seeds beyond the committed ones (tests/fuzz/seeds): small pieces of the
# real recordings, the simulator's files, the command's flags.
seeds=$work/seeds
if [[ ! -f $seeds/.made ]]; then
  rm -rf "$seeds" && mkdir -p "$seeds"/{pcd,kitti_bin,poses,world,cloud_layout,cli_flags,bag}
  cli=$build/host/esoc-lam
  $cli simulate --out "$seeds/sim" --scans 3 --seed 9 > /dev/null
  $cli map --backend reference --input "$seeds/sim" --out "$seeds/sim.pcd" --trajectory "$seeds/sim.tum" \
    --trajectory-format tum > /dev/null
  /usr/bin/python3 - "$seeds" tests/data <<'PY'
import glob, os, struct, sys
out, data = sys.argv[1], sys.argv[2]
def header_and_data(path):
    b = open(path, "rb").read()
    at = b.index(b"\nDATA ") + 1
    end = b.index(b"\n", at) + 1
    return b[:at].decode().splitlines(), b[end:]
def field_sizes(lines):
    d = {l.split()[0]: l.split()[1:] for l in lines if l and l[0].isalpha()}
    return d, [int(s) * int(c) for s, c in zip(d["SIZE"], d["COUNT"])]
def write_pcd(name, lines, encoding, points, body):
    lines = [("WIDTH %d" % points) if l.startswith("WIDTH") else ("HEIGHT 1" if l.startswith("HEIGHT") else
             ("POINTS %d" % points) if l.startswith("POINTS") else l) for l in lines]
    open(os.path.join(out, "pcd", name), "wb").write(("\n".join(lines) + "\nDATA %s\n" % encoding).encode() + body)
def literal_lzf(raw):  # LZF literal runs of at most 32 bytes
    return b"".join(bytes([len(raw[i:i + 32]) - 1]) + raw[i:i + 32] for i in range(0, len(raw), 32))
for path in [sorted(glob.glob(data + "/balm_indoor_5m/scans/*.pcd"))[0],
             sorted(glob.glob(data + "/nebula_16beam/vlp16/*.pcd"))[0],
             sorted(glob.glob(data + "/nebula_16beam/helios16p/*.pcd"))[0]]:
    lines, body = header_and_data(path)
    fields, sizes = field_sizes(lines)
    step, n = sum(sizes), 40
    rows = [body[i * step:(i + 1) * step] for i in range(n)]
    base = os.path.basename(os.path.dirname(path)) + "-" + os.path.basename(path)[:-4]
    write_pcd(base + "-binary.pcd", lines, "binary", n, b"".join(rows))
    soa = b""
    at = 0
    for s in sizes:
        soa += b"".join(r[at:at + s] for r in rows)
        at += s
    lzf = literal_lzf(soa)
    write_pcd(base + "-compressed.pcd", lines, "binary_compressed", n, struct.pack("<II", len(lzf), len(soa)) + lzf)
    fmt = {("F", "4"): "f", ("F", "8"): "d", ("U", "1"): "B", ("U", "2"): "H", ("U", "4"): "I", ("I", "1"): "b",
           ("I", "2"): "h", ("I", "4"): "i"}
    text = ""
    for r in rows:
        at, vals = 0, []
        for t, s, c in zip(fields["TYPE"], fields["SIZE"], fields["COUNT"]):
            for _ in range(int(c)):
                vals.append(struct.unpack("<" + fmt[(t, s)], r[at:at + int(s)])[0])
                at += int(s)
        text += " ".join(repr(v) for v in vals) + "\n"
    write_pcd(base + "-ascii.pcd", lines, "ascii", n, text.encode())
sim = os.path.join(out, "sim")
for i, scan in enumerate(sorted(glob.glob(sim + "/velodyne/*.bin"))):
    b = open(scan, "rb").read()
    open(os.path.join(out, "kitti_bin", "sim%d.bin" % i), "wb").write(b[:16 * 64])
    # the same points as a PointCloud2: x y z intensity float32, 16-byte points
    layout = struct.pack("<HHHIBB", 1, 64, 16, 16 * 64, 0, 4)
    for name, off in [(0, 0), (1, 4), (2, 8), (3, 12)]:
        layout += struct.pack("<BHBB", name, off, 7, 1)
    open(os.path.join(out, "cloud_layout", "sim%d.bin" % i), "wb").write(layout + b[:16 * 64])
poses = open(sim + "/poses.txt", "rb").read().splitlines(True)
open(os.path.join(out, "poses", "sim-kitti.txt"), "wb").write(b"\x01" + b"".join(poses[:3]))
open(os.path.join(out, "poses", "sim-auto.txt"), "wb").write(b"\x00" + b"".join(poses[:3]))
tum = open(os.path.join(out, "sim.tum"), "rb").read().splitlines(True)
open(os.path.join(out, "poses", "sim-tum.txt"), "wb").write(b"\x02" + b"".join(tum[:4]))
csv = open(data + "/balm_indoor_5m/alidarPose.csv", "rb").read().splitlines(True)
open(os.path.join(out, "poses", "balm-csv.txt"), "wb").write(b"\x03" + b"".join(csv[:8]))
open(os.path.join(out, "world", "sim.txt"), "wb").write(open(sim + "/world.txt", "rb").read())
# a folder of three 64-point scans, for the bags below
os.makedirs(os.path.join(out, "small", "velodyne"))
open(os.path.join(out, "small", "poses.txt"), "wb").write(b"".join(poses[:3]))
for i in range(3):
    b = open(os.path.join(out, "kitti_bin", "sim%d.bin" % i), "rb").read()
    open(os.path.join(out, "small", "velodyne", "%06d.bin" % i), "wb").write(b)
PY
  # Bags of those scans, each compression; the first byte is the options'.
  # The bag structure's seeds are the bags; the messages' are those in the
  # uncompressed one, each after a byte for its type.
  if [[ -x $build/tests/esoc-write-bag ]]; then
    mkdir -p "$seeds"/{bag_check,ros_message}
    for c in none bz2 lz4; do
      $build/tests/esoc-write-bag --input "$seeds/small" --out "$seeds/bag_check/$c.bag" --compression $c > /dev/null
      { printf '\x00'; cat "$seeds/bag_check/$c.bag"; } > "$seeds/bag/$c.bin"
      { printf '\x0f'; cat "$seeds/bag_check/$c.bag"; } > "$seeds/bag/$c-options.bin"
    done
    /usr/bin/python3 - "$seeds/bag_check/none.bag" "$seeds/ros_message" <<'PY'
import struct, sys
b, out = open(sys.argv[1], "rb").read(), sys.argv[2]
def fields(h):
    f, at = {}, 0
    while at < len(h):
        n = struct.unpack_from("<I", h, at)[0]
        k, _, v = h[at + 4:at + 4 + n].partition(b"=")
        f[k], at = v, at + 4 + n
    return f
def records(buf, at=0):
    while at + 8 <= len(buf):
        hl = struct.unpack_from("<I", buf, at)[0]
        h = fields(buf[at + 4:at + 4 + hl])
        dl = struct.unpack_from("<I", buf, at + 4 + hl)[0]
        yield h, buf[at + 8 + hl:at + 8 + hl + dl]
        at += 8 + hl + dl
kind = {b"sensor_msgs/PointCloud2": 0, b"nav_msgs/Odometry": 1, b"sensor_msgs/Imu": 2, b"tf2_msgs/TFMessage": 3}
types, n = {}, 0
for h, data in records(b, 13):
    if h[b"op"] != b"\x05":
        continue
    for ih, idata in records(data):
        if ih[b"op"] == b"\x07":
            types[ih[b"conn"]] = fields(idata)[b"type"]
        elif ih[b"op"] == b"\x02" and types.get(ih[b"conn"]) in kind:
            open("%s/msg%d.bin" % (out, n), "wb").write(bytes([kind[types[ih[b"conn"]]]]) + idata)
            n += 1
PY
  fi
  # The command's flags: its dictionary and a seed per command line of the usage text.
  $cli help 2>&1 | grep -o -- '--[a-z0-9-]*' | sort -u | sed 's/.*/"&"/' > "$work/cli.dict"
  for word in paper hash off planar 6dof reference opencl device zero-copy kitti tum csv auto world lidar; do
    echo "\"$word\"" >> "$work/cli.dict"
  done
  $cli help 2>&1 | grep -- '--' | sed -n '1,40p' | nl -ba | while read -r n line; do
    tr ' ' '\n' <<< "$line" | grep -v '^[][|]*$' | tr -d '[]' > "$seeds/cli_flags/usage$n.txt"
  done
  touch "$seeds/.made"
fi

dict_of() {
  case $1 in
    pcd) echo tests/fuzz/pcd.dict ;;
    poses) echo tests/fuzz/poses.dict ;;
    world) echo tests/fuzz/world.dict ;;
    bag | bag_check) echo tests/fuzz/bag.dict ;;
    cli_flags) echo "$work/cli.dict" ;;
  esac
}
run_one() {
  local t=$1 corpus=$work/corpus/$1 dict
  mkdir -p "$corpus"
  dict=$(dict_of "$t")
  "$build/tests/fuzz/fuzz_$t" "$limit" -print_final_stats=1 -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$work/crashes/$t-" ${dict:+-dict=$dict} "$corpus" \
    $(for d in "tests/fuzz/seeds/$t" "$seeds/$t"; do [[ -d $d ]] && echo "$d"; done) > "$work/$t.log" 2>&1
}
status=0
pids=()
for t in "${targets[@]}"; do
  run_one "$t" & pids+=($!)
  if ((${#pids[@]} == jobs)); then wait "${pids[0]}" || true; pids=("${pids[@]:1}"); fi
done
wait || true
for t in "${targets[@]}"; do
  log=$work/$t.log
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  speed=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  took=$(grep -o 'runs in [0-9]* second' "$log" | grep -o '[0-9]*' || echo "?")
  corpus=$(find "$work/corpus/$t" -type f | wc -l)
  if grep -qE '^==[0-9]+==ERROR|^SUMMARY: |Test unit written to' "$log"; then
    status=1
    printf '%-13s CRASH: %s\n' "$t" "$(grep -o 'Test unit written to .*' "$log" | head -1)"
    grep -E 'ERROR|SUMMARY' "$log" | head -3
  else
    printf '%-13s %10s executions in %s s (%s/s), corpus %s inputs, no crash\n' "$t" "$runs" "$took" "$speed" "$corpus"
  fi
done
exit $status
