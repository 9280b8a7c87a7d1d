# The keyword model: no dependency beyond the standard library and diagnostics.
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shortcuts.table)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/shortcuts.table PRISM_SHORTCUT_TABLE)
configure_file(src/builtin_shortcuts.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_shortcuts.cpp @ONLY)

prism_library(variants
  SOURCES
    src/keyword_declaration.cpp
    src/variant_key.cpp
    src/shortcut_table.cpp
    src/keyword_pragmas.cpp
    src/expansion.cpp
    src/selection.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_shortcuts.cpp
  PUBLIC prism_diagnostics)
