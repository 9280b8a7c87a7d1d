# The CPU reference renderer (docs/VALIDATION.md): the standard lighting model
# in double precision over the scene model. It links scene/ only, so the
# linker keeps GPU code and the compiler out of it.
add_library(prism_reference
  src/rasterizer.cpp
  src/standard_brdf.cpp
  src/falloff.cpp
  src/light_source.cpp
  src/vertex_lights.cpp
  src/sh_lighting.cpp
  src/sky.cpp
  src/standard_material.cpp
  src/unity_material.cpp
  src/unity_standard.cpp
  src/unlit_model.cpp
  src/vertex_lit.cpp
  src/fog.cpp
  src/legacy_lighting.cpp
  src/reflection_probe.cpp
  src/object_lighting.cpp
  src/coverage.cpp
  src/reference_renderer.cpp
  src/reference_comparison.cpp
  src/texel_precision.cpp
)
target_include_directories(prism_reference PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(prism_reference PUBLIC prism_scene prism_diagnostics PRIVATE prism_warnings)
