add_library(prism_diagnostics
  src/diagnostic.cpp
  src/json_document.cpp
)
target_include_directories(prism_diagnostics PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_diagnostics PROPERTIES EXPORT_NAME diagnostics)
add_library(Prism::diagnostics ALIAS prism_diagnostics)
target_compile_features(prism_diagnostics PUBLIC cxx_std_17)
# JSON inputs (scenes, collections, manifests) report problems by JSON path.
target_link_libraries(prism_diagnostics
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE $<BUILD_INTERFACE:prism_warnings>)
