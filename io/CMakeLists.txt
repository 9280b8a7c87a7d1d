# Files in and out: whole-file reads that report where the file is, and
# writes that readers see complete or not at all.
add_library(prism_io
  src/read_file.cpp
  src/atomic_file.cpp
)
target_include_directories(prism_io PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_io PROPERTIES EXPORT_NAME io)
add_library(Prism::io ALIAS prism_io)
target_compile_features(prism_io PUBLIC cxx_std_17)
target_link_libraries(prism_io PUBLIC prism_diagnostics PRIVATE $<BUILD_INTERFACE:prism_warnings>)
