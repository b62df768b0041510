#!/usr/bin/env bash
# Renders the README gallery and the time series its plots are made from.
# Usage: bash docs/figures/make_gallery.sh   (from the repository root, after scripts/build;
# about 2-3 minutes on one core)
set -euo pipefail
cd "$(dirname "$0")/../.."
A=build/src/abrods
out=docs/figures
data=docs/data/viz
mkdir -p "$data"

# A filled trap: the default scene (periodic box, 90 degree trap, persistent rods).
$A --quiet --duration 150 --output.png "$out/gallery_filled.png" \
   --output.timeseries "$data/filled.csv"
# An empty trap: the same scene with the theory's tau = 0.16 s.
$A --quiet --duration 150 --tau 0.16 --output.png "$out/gallery_empty.png" \
   --output.timeseries "$data/empty.csv"
# Sorting: persistent A rods (tau 20 s) and noisy B rods (tau 0.5 s), 150 each.
$A --quiet --config /dev/null --box.type periodic --box.side 8.685 --trap.theta 90 \
   --species A,B --A.tau 20 --B.tau 0.5 --A.count 150 --B.count 150 --duration 150 \
   --output.png "$out/gallery_sorting.png" --output.timeseries "$data/sorting.csv"
