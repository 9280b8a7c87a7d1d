# `cmake --install`: the prism executable, the libraries and their headers,
# the shader library and a package config. find_package(Prism CONFIG) gives
# Prism::runtime (with diagnostics, variants and manifest), Prism::prism and
# prism_add_shaders(); COMPONENTS compiler adds Prism::compiler and
# Prism::tools, and only then are glslang, SPIRV-Tools and SPIRV-Cross looked
# for. prism_reference, prism_validation, prism_embed and the CLI libraries
# are private to this build: the prism executable carries them.

include(CMakePackageConfigHelpers)

set(PRISM_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Prism CACHE STRING
    "Where the package config goes, relative to the prefix")

install(TARGETS prism prism_runtime prism_scene prism_manifest prism_variants prism_io prism_diagnostics
  EXPORT PrismTargets
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS prism_compiler prism_tools
  EXPORT PrismCompilerTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
foreach(module IN ITEMS diagnostics io variants manifest compiler scene runtime tools)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()
# The installed prism looks for it at <bin>/../share/prism/shaderlib; other
# programs get its place from the package (Prism_SHADERLIB_DIR).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaderlib/ DESTINATION ${CMAKE_INSTALL_DATADIR}/prism/shaderlib
  FILES_MATCHING PATTERN "*.cginc")

install(EXPORT PrismTargets NAMESPACE Prism:: DESTINATION ${PRISM_INSTALL_CMAKEDIR})
install(EXPORT PrismCompilerTargets NAMESPACE Prism:: DESTINATION ${PRISM_INSTALL_CMAKEDIR})
set(PRISM_SHADERLIB_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/prism/shaderlib)
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/PrismConfig.cmake.in
  ${PROJECT_BINARY_DIR}/PrismConfig.cmake
  INSTALL_DESTINATION ${PRISM_INSTALL_CMAKEDIR}
  PATH_VARS PRISM_SHADERLIB_INSTALL_DIR)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/PrismConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES
  ${PROJECT_BINARY_DIR}/PrismConfig.cmake
  ${PROJECT_BINARY_DIR}/PrismConfigVersion.cmake
  ${CMAKE_CURRENT_LIST_DIR}/PrismShaders.cmake
  DESTINATION ${PRISM_INSTALL_CMAKEDIR})
