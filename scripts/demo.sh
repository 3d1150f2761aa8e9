#!/usr/bin/env bash
# The demo: the paper's channel case 1 (D = 2 m, H = 12 m, phi = 30 deg) and
# the digester's viscous case 2 (36x82), each set up, run and post-processed
# into demo/. Idempotent: re-running replaces the demo cases.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
fg=.venv/bin/foamgran
mkdir -p demo
$fg setup channel demo/channel --force
$fg run demo/channel
$fg post demo/channel
$fg setup vessel demo/vessel_case2 --preset paper-case2 --force
$fg run demo/vessel_case2
$fg post demo/vessel_case2
echo "demo: figures in demo/*/post/, summaries in demo/*/post/summary.json,"
echo "      ParaView: demo/*/case.foam or demo/*/VTK/"
