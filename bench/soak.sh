#!/usr/bin/env bash
# Memory over long runs: the simulated --realistic loop (589 scans) linked
# into a folder of as many scans as the longest run (symbolic links, the
# poses and times repeated), then mapped by each engine and backend (the
# hash engine with 6-DoF registration), every output on (report,
# trajectory), and the peak resident memory of each run printed (kB, from
# getrusage of the finished child). Flat memory: the same peak at 1k and
# 100k scans. Usage: bench/soak.sh [SCANS ...]  (default 1000 10000 100000)
set -euo pipefail
cd "$(dirname "$0")/.."
counts=("${@:-1000 10000 100000}")
read -r -a counts <<< "${counts[*]}"
cli=build/host/esoc-lam
w=build/soak
longest=0
for n in "${counts[@]}"; do ((n > longest)) && longest=$n; done
mkdir -p "$w"
[[ -f $w/base/poses.txt ]] || $cli simulate --out "$w/base" --realistic --seed 15 > /dev/null
if [[ ! -f $w/loop/.scans || $(cat "$w/loop/.scans") -lt $longest ]]; then
  rm -rf "$w/loop"
  /usr/bin/python3 - "$w" "$longest" <<'PY'
import os, sys
w, n = sys.argv[1], int(sys.argv[2])
base = os.path.abspath(os.path.join(w, "base"))
loop = os.path.join(w, "loop")
os.makedirs(os.path.join(loop, "velodyne"))
poses = open(os.path.join(base, "poses.txt")).read().splitlines()
m = len(poses)
for i in range(n):
    os.symlink(os.path.join(base, "velodyne", "%06d.bin" % (i % m)), os.path.join(loop, "velodyne", "%06d.bin" % i))
with open(os.path.join(loop, "poses.txt"), "w") as f:
    f.writelines(poses[i % m] + "\n" for i in range(n))
with open(os.path.join(loop, "times.txt"), "w") as f:
    f.writelines("%.1f\n" % (0.1 * i) for i in range(n))
open(os.path.join(loop, ".scans"), "w").write(str(n))
PY
fi
peak_kb() {  # the command's peak RSS, its output to $w/last.log
  /usr/bin/python3 -c '
import resource, subprocess, sys
r = subprocess.run(sys.argv[2:], stdout=open(sys.argv[1], "w"), stderr=subprocess.STDOUT)
if r.returncode: sys.exit(open(sys.argv[1]).read())
print(resource.getrusage(resource.RUSAGE_CHILDREN).ru_maxrss)' "$w/last.log" "$@"
}
# What opening a long folder costs: one scan mapped from the loop's own
# folder and from the long one.
small=$(peak_kb $cli map --input "$w/base" --backend reference --max-scans 1 --out "$w/map.pcd")
large=$(peak_kb $cli map --input "$w/loop" --backend reference --max-scans 1 --out "$w/map.pcd")
echo "peak RSS, 1 scan mapped from a folder of $(cat "$w/base/times.txt" | wc -l) scans: $small kB, of $longest scans: $large kB"
printf '%-34s' "peak RSS (kB) after scans:"; printf '%10s' "${counts[@]}"; printf '%14s\n' "growth kB"
for config in "paper reference" "paper opencl" "hash reference" "hash opencl"; do
  read -r engine backend <<< "$config"
  extra=()
  [[ $engine == hash ]] && extra=(--registration 6dof)
  printf '%-34s' "$engine $backend ${extra[*]}"
  first=
  for n in "${counts[@]}"; do
    kb=$(peak_kb $cli map --input "$w/loop" --engine "$engine" --backend "$backend" "${extra[@]}" --max-scans "$n" \
      --out "$w/map.pcd" --report "$w/report.json" --trajectory "$w/trajectory.txt")
    printf '%10s' "$kb"
    first=${first:-$kb}
  done
  printf '%14s\n' "$((kb - first))"
done
