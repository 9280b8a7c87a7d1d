find_package(GTest REQUIRED)
include(GoogleTest)

add_library(prism_test_support STATIC support/run_command.cpp support/example_scenes.cpp support/json_mutations.cpp
  support/unity_corpus.cpp)
target_include_directories(prism_test_support PUBLIC support)
target_compile_definitions(prism_test_support PUBLIC
  PRISM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PRISM_EXECUTABLE="$<TARGET_FILE:prism>")
target_link_libraries(prism_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json PRIVATE util)  # util: forkpty
add_dependencies(prism_test_support prism)
# `prism --version`'s first line, for the CLI tests.
if(PRISM_MIMALLOC AND NOT PRISM_FUZZ)
  set(_prism_test_allocator "mimalloc")
else()
  set(_prism_test_allocator "")
endif()
set_source_files_properties(unit/cli_test.cpp PROPERTIES COMPILE_DEFINITIONS
  "PRISM_TEST_VERSION=\"${PROJECT_VERSION}\";PRISM_TEST_ALLOCATOR=\"${_prism_test_allocator}\"")

# The golden image rule, for the render tests and for scripts.
add_library(prism_golden_image STATIC support/golden_image.cpp)
target_include_directories(prism_golden_image PUBLIC support)
target_link_libraries(prism_golden_image PUBLIC prism_runtime PRIVATE prism_warnings)
add_executable(prism_compare_golden support/compare_golden_main.cpp)
target_link_libraries(prism_compare_golden PRIVATE prism_golden_image prism_warnings)

add_executable(prism_unit_tests
  unit/variants_test.cpp
  unit/stripping_test.cpp
  unit/shortcut_table_test.cpp
  unit/unity_profile_test.cpp
  unit/lexer_test.cpp
  unit/pragma_scanner_test.cpp
  unit/parser_test.cpp
  unit/manifest_test.cpp
  unit/manifest_cli_test.cpp
  unit/material_resolution_test.cpp
  unit/cli_test.cpp
  unit/cli_preamble_test.cpp
  unit/diagnostics_output_test.cpp
  unit/content_hash_test.cpp
  unit/compile_test.cpp
  unit/compile_steps_test.cpp
  unit/spirv_tools_test.cpp
  unit/task_pool_test.cpp
  unit/build_record_test.cpp
  unit/optional_declarations_test.cpp
  unit/depfile_test.cpp
  unit/embed_test.cpp
  unit/embedded_build_test.cpp
  unit/renderer_test.cpp
  unit/mesh_test.cpp
  unit/pass_selection_test.cpp
  unit/malformed_input_test.cpp
  unit/hostile_input_test.cpp
  unit/io_test.cpp
  unit/json_output_test.cpp
  unit/json_docs_test.cpp
  unit/blob_checks_test.cpp
  unit/source_text_test.cpp
  unit/image_test.cpp
  unit/lighting_test.cpp
  unit/vulkan_test.cpp
  unit/uniform_writer_test.cpp
  unit/engine_uniforms_test.cpp
  unit/reflection_probe_test.cpp
  unit/reference_test.cpp
  unit/legacy_lighting_test.cpp
  unit/validation_report_test.cpp
  unit/unity_compat_test.cpp
  unit/heat_map_test.cpp
  unit/accuracy_plot_test.cpp
  ${PROJECT_SOURCE_DIR}/bench/accuracy/accuracy_plot.cpp
)
target_include_directories(prism_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(prism_unit_tests PRIVATE prism_cli prism_runtime prism_reference prism_test_support GTest::gtest_main prism_warnings)
gtest_discover_tests(prism_unit_tests DISCOVERY_TIMEOUT 60)
# prism_add_shaders in this tree: the tutorial shader, stripped to the
# variants of a collection, compiled by the build with a Unity version, tier
# and defines, and linked into the unit tests (unit/embedded_build_test.cpp).
prism_add_shaders(prism_unit_tests EMBED
  SHADERS "${PROJECT_SOURCE_DIR}/examples/tutorial/My First Lighting Shader.shader"
  COLLECTION fixtures/cmake/point-and-spot.collection.json
  UNITY_VERSION 5.4
  TIER 2
  DEFINES PRISM_EMBEDDED_BUILD "PRISM_BUILD_NOTE=a b")

add_executable(prism_golden_tests golden/golden_test.cpp)
target_link_libraries(prism_golden_tests PRIVATE prism_test_support GTest::gtest_main)
# Discovered when ctest runs, so a new golden file needs no rebuild.
gtest_discover_tests(prism_golden_tests TEST_PREFIX "golden." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

add_executable(prism_render_tests golden/render_test.cpp)
target_link_libraries(prism_render_tests PRIVATE prism_golden_image prism_test_support GTest::gtest_main)
gtest_discover_tests(prism_render_tests TEST_PREFIX "render." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

add_executable(prism_collection_tests golden/collection_test.cpp)
target_link_libraries(prism_collection_tests PRIVATE prism_test_support GTest::gtest_main)
gtest_discover_tests(prism_collection_tests TEST_PREFIX "collection." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

# The CMake integration end to end: install this build, then build and run
# examples/cmake-consumer against it with Ninja and with Unix Makefiles.
add_test(NAME cmake.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/consumer_test.sh
          ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/examples/cmake-consumer $<TARGET_FILE:prism_compare_golden>)
set_tests_properties(cmake.consumer PROPERTIES LABELS cmake TIMEOUT 600)

# A program that links only the runtime carries no shader compiler (the
# consumer above is checked the same way, installed); the check must see one
# where there is one (prism_bootstrap links the compiler).
add_test(NAME link.runtime_only_has_no_compiler
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/no_compiler_symbols.sh $<TARGET_FILE:prism_render_bench>)
add_test(NAME link.compiler_symbols_are_found
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cmake/no_compiler_symbols.sh $<TARGET_FILE:prism_bootstrap>)
set_tests_properties(link.runtime_only_has_no_compiler link.compiler_symbols_are_found PROPERTIES LABELS link)
set_tests_properties(link.compiler_symbols_are_found PROPERTIES WILL_FAIL TRUE)


# `prism validate` over the tutorial shader and the example scenes, against the CPU reference.
add_executable(prism_validation_tests validation/validation_test.cpp)
target_link_libraries(prism_validation_tests PRIVATE prism_test_support prism_scene GTest::gtest_main nlohmann_json::nlohmann_json)
gtest_discover_tests(prism_validation_tests TEST_PREFIX "validation." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS validation)

# Numerical stability at the extremes: the tutorial shader over a sweep of
# distances, intensities, ranges, spot angles and degenerate geometry.
add_executable(prism_stability_tests stability/stability_test.cpp)
target_link_libraries(prism_stability_tests PRIVATE prism_compiler prism_runtime prism_reference prism_test_support GTest::gtest_main prism_warnings)
gtest_discover_tests(prism_stability_tests TEST_PREFIX "stability." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS stability)

# The bundled shader library's Unity 5.x API: fixtures, a render of its
# formulas, and Unity 5.4's built-in shaders against it (skipped without ../shared/unity).
add_executable(prism_shaderlib_tests shaderlib/shaderlib_test.cpp)
target_link_libraries(prism_shaderlib_tests PRIVATE prism_compiler prism_runtime prism_test_support GTest::gtest_main prism_warnings)
gtest_discover_tests(prism_shaderlib_tests TEST_PREFIX "shaderlib." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS shaderlib)

# Unity's built-in shaders (../shared/unity or $PRISM_UNITY_SHADERS; skipped without them).
add_executable(prism_corpus_tests corpus/builtin_shaders_test.cpp corpus/unity_includes_test.cpp
  corpus/family_models_test.cpp)
target_link_libraries(prism_corpus_tests PRIVATE prism_golden_image prism_test_support GTest::gtest_main prism_warnings)
gtest_discover_tests(prism_corpus_tests TEST_PREFIX "corpus." DISCOVERY_TIMEOUT 60
  PROPERTIES LABELS corpus TIMEOUT 900)

# The module graph of docs/ARCHITECTURE.md, checked on every #include.
# `prism variants -` reads the shader from standard input.
add_test(NAME cli.stdin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/stdin_test.sh $<TARGET_FILE:prism> ${PROJECT_SOURCE_DIR})
add_test(NAME cli.depfile_make COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/depfile_make_test.sh $<TARGET_FILE:prism> ${PROJECT_SOURCE_DIR})

add_test(NAME architecture.module_graph
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/architecture/module_graph_test.sh ${PROJECT_SOURCE_DIR})


# The remote cache and sharded builds against nginx on a loopback port.
add_executable(prism_remote_tests remote/remote_cache_test.cpp support/nginx_server.cpp)
target_link_libraries(prism_remote_tests PRIVATE prism_test_support GTest::gtest_main prism_warnings)
gtest_discover_tests(prism_remote_tests TEST_PREFIX "remote." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
  PROPERTIES LABELS remote)

# kill -9 at random points and two compiles sharing a cache and an output folder (docs/TESTING.md).
add_test(NAME faults.kill_and_concurrency
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/kill_and_concurrency.sh $<TARGET_FILE:prism> ${PROJECT_SOURCE_DIR} 6)
set_tests_properties(faults.kill_and_concurrency PROPERTIES LABELS faults)

# Scenes of Unity's own built-in shaders (skyboxes, Standard); skipped without the corpus.
add_executable(prism_unity_scene_tests golden/unity_scenes_test.cpp)
target_link_libraries(prism_unity_scene_tests PRIVATE prism_golden_image prism_test_support GTest::gtest_main)
gtest_discover_tests(prism_unity_scene_tests TEST_PREFIX "unity_scene." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)

# Every resource kind reflected and bound: storage buffers, texture arrays, separate samplers.
add_executable(prism_resource_tests golden/resource_kinds_test.cpp)
target_link_libraries(prism_resource_tests PRIVATE prism_golden_image prism_test_support GTest::gtest_main)
gtest_discover_tests(prism_resource_tests TEST_PREFIX "resources." DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
