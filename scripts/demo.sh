#!/usr/bin/env bash
# The demo: set up, run and post the paper's channel case 1 (D = 2 m,
# H = 12 m, phi = 30 deg) into demo/channel. Idempotent: re-running replaces
# the demo case.
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/bootstrap.sh
fg=.venv/bin/foamgran
mkdir -p demo
$fg setup channel demo/channel --force
$fg run demo/channel
$fg post demo/channel
echo "demo: figures in demo/channel/post/, summary in demo/channel/post/summary.json,"
echo "      ParaView: demo/channel/case.foam or demo/channel/VTK/"
