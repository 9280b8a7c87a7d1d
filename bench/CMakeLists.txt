# Links the runtime only, as a game does: the shaders it draws are compiled by
# the build, once per colour space (the example scenes use both).
add_executable(prism_render_bench render/render_bench.cpp)
target_include_directories(prism_render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prism_render_bench PRIVATE prism_runtime prism_warnings)
set(bench_shaders "${PROJECT_SOURCE_DIR}/examples/tutorial/My First Lighting Shader.shader")
set(bench_manifests "${CMAKE_CURRENT_BINARY_DIR}/prism/render-bench")
prism_add_shaders(prism_render_bench SHADERS ${bench_shaders} OUTPUT_DIR "${bench_manifests}/gamma")
prism_add_shaders(prism_render_bench SHADERS ${bench_shaders} COLOR_SPACE linear OUTPUT_DIR "${bench_manifests}/linear")
target_compile_definitions(prism_render_bench PRIVATE
  PRISM_BENCH_GAMMA_MANIFESTS="${bench_manifests}/gamma" PRISM_BENCH_LINEAR_MANIFESTS="${bench_manifests}/linear")

# The speed/accuracy trade: docs/ACCURACY.md, bench/accuracy/run.sh. It
# compiles its configurations (half precision or not) on the fly.
add_executable(prism_accuracy_bench accuracy/accuracy_bench.cpp accuracy/accuracy_plot.cpp)
target_include_directories(prism_accuracy_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prism_accuracy_bench PRIVATE prism_tools prism_reference prism_warnings)
target_compile_definitions(prism_accuracy_bench PRIVATE PRISM_BUILD_TREE_SHADERLIB_DIR="${PROJECT_SOURCE_DIR}/shaderlib")
