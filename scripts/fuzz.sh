#!/usr/bin/env bash
# Builds the fuzzers with clang (libFuzzer + ASan + UBSan) into build-fuzz/
# and runs each for SECONDS (default 60): the ShaderLab parser on the golden
# shaders, the manifest reader on the manifests in the tree.
# FUZZERS="manifest" scripts/fuzz.sh 120 runs only the manifest reader's.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
fuzzers="${FUZZERS:-parser manifest}"
PRISM_INSTALL_FUZZ=1 scripts/install-deps.sh
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPRISM_FUZZ=ON
for fuzzer in $fuzzers; do
  cmake --build build-fuzz --target "prism_${fuzzer}_fuzzer"
  corpus="build-fuzz/corpus-$fuzzer"
  mkdir -p "$corpus"
  case "$fuzzer" in
    parser) find tests/golden examples -name '*.shader' -exec cp {} "$corpus/" \; ; max_len=65536 ;;
    manifest) find tests examples -name '*.manifest.json' -exec cp {} "$corpus/" \; ; max_len=131072 ;;
  esac
  "build-fuzz/bin/prism_${fuzzer}_fuzzer" "$corpus" -max_total_time="$seconds" -max_len="$max_len" -timeout=10 \
    -rss_limit_mb=4096 -print_final_stats=1
done
