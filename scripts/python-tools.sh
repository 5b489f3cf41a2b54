#!/usr/bin/env bash
# The Python tools used as independent checks, in a venv in .venv-tools/
# (git ignores it; every build's tests use it): the mcap library and its
# ROS 2 decoder, which read the MCAP esoc-lam writes
# (tests/support/read_mcap.py), and rosbags, which with mcap writes the
# rosbag2 recordings of tests/data/rosbag2/make.py and the benchmark's.
# Pinned; a quick no-op when present. The venv sees Debian's packages
# (python3-yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
venv=.venv-tools
if [[ -x $venv/bin/python3 ]] && "$venv/bin/python3" -c 'import mcap, mcap_ros2, rosbags' 2>/dev/null; then exit 0; fi
scripts/install-deps.sh python3-venv
python3 -m venv --system-site-packages "$venv"
"$venv/bin/python3" -m pip install --quiet --disable-pip-version-check mcap==1.6.0 mcap-ros2-support==0.5.5 rosbags==0.11.9
