#!/usr/bin/env bash
# no_compiler_symbols.sh PROGRAM...: fails when a program that links only the
# runtime carries the shader compiler: glslang, SPIRV-Tools or SPIRV-Cross
# symbols, C++ (demangled namespaces) or C APIs. Prints each program's
# stripped size.
set -euo pipefail

# glslang::, spvtools::, spirv_cross:: and the C APIs: SPIRV-Tools (spvContextCreate,
# spvValidate, ...), SPIRV-Cross (spvc_*), glslang (glslang_*, and Sh* of its old interface).
pattern='glslang::|spvtools::|spirv_cross::|(^| )spv[A-Z][A-Za-z]*$|(^| )spvc_|(^| )glslang_|(^| )Sh(Initialize|Finalize|Compile|ConstructCompiler)'
status=0
for program in "$@"; do
  [[ -f $program ]] || { echo "no_compiler_symbols: no program $program" >&2; exit 2; }
  symbols=$(nm -C --defined-only "$program" | sed 's/^[0-9a-f]* *[A-Za-z] //')
  [[ -n $symbols ]] || { echo "no_compiler_symbols: $program has no symbol table" >&2; exit 2; }
  found=$(grep -E "$pattern" <<<"$symbols" || true)
  stripped=$(mktemp)
  strip -o "$stripped" "$program"
  size=$(stat -c %s "$stripped")
  rm -f "$stripped"
  if [[ -n $found ]]; then
    echo "$program: $(wc -l <<<"$found") shader compiler symbols, for example:" >&2
    head -5 <<<"$found" >&2
    status=1
  else
    echo "$program: no shader compiler symbols ($(wc -l <<<"$symbols") symbols, $size bytes stripped)"
  fi
done
exit $status
