# What a compiled shader is, as plain typed data, with its one JSON writer and
# reader, and content hashes and output file names. Shared by the compiler
# (writes) and the runtime (reads); no glslang, no Vulkan.
add_library(prism_manifest
  src/render_state.cpp
  src/reflection.cpp
  src/shader_property.cpp
  src/manifest.cpp
  src/manifest_writer.cpp
  src/manifest_reader.cpp
  src/content_hash.cpp
  src/manifest_files.cpp
)
target_include_directories(prism_manifest PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_manifest PROPERTIES EXPORT_NAME manifest)
add_library(Prism::manifest ALIAS prism_manifest)
target_compile_features(prism_manifest PUBLIC cxx_std_17)
target_link_libraries(prism_manifest
  PUBLIC prism_variants prism_scene prism_diagnostics nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:prism_warnings>)
