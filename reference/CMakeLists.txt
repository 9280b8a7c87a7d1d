# The CPU reference renderer (docs/VALIDATION.md): the standard lighting model
# in double precision over the scene model. It uses the runtime only for the
# scene model, light assignment, meshes, images and math — never its frame
# plan, uniforms or GPU code.
add_library(prism_reference
  src/rasterizer.cpp
  src/color_space.cpp
  src/standard_brdf.cpp
  src/falloff.cpp
  src/light_source.cpp
  src/vertex_lights.cpp
  src/sh_lighting.cpp
  src/sky.cpp
  src/standard_material.cpp
  src/object_lighting.cpp
  src/coverage.cpp
  src/reference_renderer.cpp
  src/reference_comparison.cpp
)
target_include_directories(prism_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prism_reference PUBLIC prism_runtime prism_diagnostics PRIVATE prism_warnings)
