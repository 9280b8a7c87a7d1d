# A project that uses an installed Prism: its shaders compile as part of its
# build, and it renders a scene with them. Build it with
#   cmake -S examples/cmake-consumer -B build-consumer -DCMAKE_PREFIX_PATH=<Prism's install prefix>
#   cmake --build build-consumer
#   build-consumer/render-scene examples/cmake-consumer/scene.json out.png
cmake_minimum_required(VERSION 3.20)
project(PrismCmakeConsumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(Prism CONFIG REQUIRED)

add_executable(render-scene main.cpp)
target_link_libraries(render-scene PRIVATE Prism::runtime)

# Lambert is linked into the program (EMBED); Unlit stays a manifest on disk,
# which the program finds in the folder it was built with.
prism_add_shaders(render-scene EMBED SHADERS shaders/Lambert.shader)
set(manifests ${CMAKE_CURRENT_BINARY_DIR}/manifests)
prism_add_shaders(render-scene SHADERS shaders/Unlit.shader OPTIMIZE size OUTPUT_DIR ${manifests})
target_compile_definitions(render-scene PRIVATE CONSUMER_MANIFEST_DIR="${manifests}")

# The same Unlit shader as a linear-colour-space build would compile it, with
# a define of the project's and Vulkan and OpenGL GLSL beside each blob to
# read: compiled as part of the build, not drawn.
prism_add_shaders(render-scene SHADERS shaders/Unlit.shader
  COLOR_SPACE linear DEFINES CONSUMER_TINT=2 EMIT glsl glsl-gl
  OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/linear)
