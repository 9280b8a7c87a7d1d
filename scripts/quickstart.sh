#!/usr/bin/env bash
# The main job: install dependencies, build, show the variants of the
# tutorial shader, compile every one of them to SPIR-V, and render an example
# scene with them on Vulkan (lavapipe) to a PNG.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
echo
echo "== prism variants examples/tutorial/My First Lighting Shader.shader"
build/bin/prism variants "examples/tutorial/My First Lighting Shader.shader"
echo
echo "== prism variants ... --scene examples/scenes/mixed-lights.scene.json (the variants that scene draws with)"
build/bin/prism variants "examples/tutorial/My First Lighting Shader.shader" --scene examples/scenes/mixed-lights.scene.json
echo
echo "== prism compile examples/tutorial/My First Lighting Shader.shader -o build/examples/tutorial"
build/bin/prism compile "examples/tutorial/My First Lighting Shader.shader" -o build/examples/tutorial
echo "The manifest and SPIR-V blobs are in build/examples/tutorial/ (inspect them with"
echo "'build/bin/prism reflect \"build/examples/tutorial/My First Lighting Shader.manifest.json\"')."
echo
echo "== prism render examples/scenes/mixed-lights.scene.json -o build/examples/mixed-lights.png --stats"
build/bin/prism render examples/scenes/mixed-lights.scene.json --manifest build/examples/tutorial \
  -o build/examples/mixed-lights.png --stats
echo "Rendered build/examples/mixed-lights.png on Vulkan."
