# The CPU scene model (docs/SCENE.md): math, the scene format and its loader,
# meshes, images and samplers, light assignment, SH and the procedural sky.
# No GPU code and no compiler: the runtime, the reference and validation all
# read the same model.
add_library(prism_scene
  src/math.cpp
  src/color_space.cpp
  src/scene_loader.cpp
  src/mesh.cpp
  src/image.cpp
  src/png.cpp
  src/unity_textures.cpp
  src/cube_image.cpp
  src/sampling.cpp
  src/stb_impl.cpp
  src/image_compare.cpp
  src/light_assignment.cpp
  src/spherical_harmonics.cpp
  src/procedural_sky.cpp
)
target_include_directories(prism_scene PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_scene PROPERTIES EXPORT_NAME scene)
add_library(Prism::scene ALIAS prism_scene)
target_compile_features(prism_scene PUBLIC cxx_std_17)
target_link_libraries(prism_scene
  PUBLIC prism_io prism_diagnostics
  PRIVATE $<BUILD_INTERFACE:prism_warnings>)
