# The keyword model: no dependency beyond the standard library and diagnostics.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shortcuts.table)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shortcuts.table PRISM_SHORTCUT_TABLE)
configure_file(src/builtin_shortcuts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_shortcuts.cpp @ONLY)

add_library(prism_variants
  src/keyword_declaration.cpp
  src/variant_key.cpp
  src/shortcut_table.cpp
  src/keyword_pragmas.cpp
  src/expansion.cpp
  src/selection.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_shortcuts.cpp
)
target_include_directories(prism_variants PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(prism_variants PROPERTIES EXPORT_NAME variants)
add_library(Prism::variants ALIAS prism_variants)
target_compile_features(prism_variants PUBLIC cxx_std_17)
target_link_libraries(prism_variants PUBLIC prism_diagnostics PRIVATE $<BUILD_INTERFACE:prism_warnings>)
