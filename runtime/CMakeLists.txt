# The Vulkan forward renderer over the scene model (scene/). Vulkan comes through the loader
# (libvulkan); lavapipe is the default device.
find_package(Vulkan REQUIRED)

add_library(prism_runtime
  src/vulkan_context.cpp
  src/gpu_resources.cpp
  src/render_target.cpp
  src/shader_library.cpp
  src/material_resolution.cpp
  src/unity_light_uniforms.cpp
  src/frame_plan.cpp
  src/uniform_writer.cpp
  src/renderer.cpp
  src/embedded_source.cpp
  src/variant_collector.cpp
)
target_include_directories(prism_runtime PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_runtime PROPERTIES EXPORT_NAME runtime)
add_library(Prism::runtime ALIAS prism_runtime)
target_link_libraries(prism_runtime
  PUBLIC prism_manifest prism_compiler prism_scene prism_diagnostics Vulkan::Vulkan
  PRIVATE $<BUILD_INTERFACE:prism_warnings>)
