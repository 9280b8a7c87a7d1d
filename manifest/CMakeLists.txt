# What a compiled shader is, below both compiler (writes) and runtime (reads):
# reflection as data and its JSON, content hashes, output file names. No
# glslang, SPIRV-Tools, SPIRV-Cross or Vulkan.
add_library(prism_manifest
  src/content_hash.cpp
  src/manifest_files.cpp
  src/reflection.cpp
  src/reflection_json.cpp
)
target_include_directories(prism_manifest PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_manifest PROPERTIES EXPORT_NAME manifest)
add_library(Prism::manifest ALIAS prism_manifest)
target_compile_features(prism_manifest PUBLIC cxx_std_17)
target_link_libraries(prism_manifest
  PUBLIC prism_diagnostics nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:prism_warnings>)
