add_executable(prism_render_bench render/render_bench.cpp)
target_link_libraries(prism_render_bench PRIVATE prism_runtime prism_warnings)

# The speed/accuracy trade: docs/ACCURACY.md, bench/accuracy/run.sh.
add_executable(prism_accuracy_bench accuracy/accuracy_bench.cpp accuracy/accuracy_plot.cpp)
target_link_libraries(prism_accuracy_bench PRIVATE prism_runtime prism_reference prism_warnings)
