#!/bin/sh
# The speed/accuracy benchmark (docs/ACCURACY.md): builds prism_accuracy_bench,
# runs it from the repository root and writes docs/accuracy.csv and
# docs/accuracy-plot.png.   bench/accuracy/run.sh [frames [rounds]]
set -e
cd "$(dirname "$0")/../.."
cmake --build build -j2 --target prism_accuracy_bench
build/bin/prism_accuracy_bench "${1:-15}" docs/accuracy.csv docs/accuracy-plot.png "${2:-3}"
