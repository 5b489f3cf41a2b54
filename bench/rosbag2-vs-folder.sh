#!/usr/bin/env bash
# Reading and mapping a rosbag2 recording against the folder it was written
# from: `esoc-lam map` on a simulated sequence (`esoc-lam simulate --scans
# SCANS`, default 589, the whole drive: the RS-16's 28,800 points a scan) and on the same
# scans as each kind of rosbag2 that tests/data/rosbag2/make.py writes
# (rosbags' sqlite3; the mcap library's zstd, lz4 and uncompressed chunks:
# PointCloud2 of 24-byte points, Odometry at the clouds' stamps, the mount on
# /tf_static), each engine on the reference backend, medians of 5 rounds
# of /usr/bin/time. Prints a markdown table. Needs scripts/python-tools.sh's venv.
# Usage: [SCANS=N] bench/rosbag2-vs-folder.sh
set -euo pipefail
cd "$(dirname "$0")/.."
lam=build/host/esoc-lam
[ -x "$lam" ] || scripts/build.sh --target esoc-lam
scripts/python-tools.sh
work=build/rosbag2-vs-folder
rm -rf "$work" && mkdir -p "$work"
"$lam" simulate --out "$work/seq" --scans "${SCANS:-589}" > /dev/null
PYTHONPATH=tests/data/rosbag2 .venv-tools/bin/python3 - "$work" <<'PY'
import sys
from pathlib import Path
import make
from mcap.writer import CompressionType
from rosbags.rosbag2 import StoragePlugin
work = Path(sys.argv[1])
msgs = make.messages(work / "seq")
make.write_rosbags(work / "sqlite3", msgs, StoragePlugin.SQLITE3)
for name, c in (("zstd", CompressionType.ZSTD), ("lz4", CompressionType.LZ4), ("none", CompressionType.NONE)):
    make.write_mcap(work / (name + ".mcap"), msgs, c)
PY
kinds=(sqlite3 zstd.mcap lz4.mcap none.mcap)
median() { tr ' ' '\n' | sed '/^$/d' | sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
once() {  # seconds of one esoc-lam map with these flags
  # shellcheck disable=SC2068
  /usr/bin/time -f %e "$lam" map $@ --backend reference --out "$work/map.pcd" 2>&1 > /dev/null | tail -n 1
}
input_of() { if [[ $1 == folder ]]; then echo "--input $work/seq"; else echo "--bag $work/$1"; fi; }
# Five rounds, each running every input once in turn, so that the machine's
# drift over the minutes (a shared VM's) falls on every input alike.
declare -A times
for _ in 1 2 3 4 5; do
  for engine in paper hash; do
    for k in folder "${kinds[@]}"; do
      # shellcheck disable=SC2046
      times[$engine,$k]+=" $(once $(input_of "$k") --engine "$engine")"
    done
  done
done
sizes=""
for k in "${kinds[@]}"; do sizes+=", $k $(du -sh "$work/$k" | cut -f1)"; done
echo "input: $work/seq ($(du -sh "$work/seq" | cut -f1)); recordings${sizes#,}; medians of 5 rounds"
header="| engine | folder (s) |" rule="|---|---|"
for k in "${kinds[@]}"; do header+=" $k (s) | / folder |"; rule+="---|---|"; done
echo "$header"
echo "$rule"
for engine in paper hash; do
  folder=$(median <<< "${times[$engine,folder]}")
  row="| $engine | $folder |"
  for k in "${kinds[@]}"; do
    t=$(median <<< "${times[$engine,$k]}")
    row+=" $t | $(awk -v b="$t" -v f="$folder" 'BEGIN {printf "%.2f", b / f}') |"
  done
  echo "$row"
done
