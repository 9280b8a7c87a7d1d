# prism_library(MODULE SOURCES ... [PUBLIC deps...] [PRIVATE deps...]):
# one of Prism's libraries, named prism_MODULE and Prism::MODULE, with its
# public headers in MODULE/include, installed and exported as Prism::MODULE,
# C++17 for its users too, and the project's warnings for its own sources.
function(prism_library module)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "" "SOURCES;PUBLIC;PRIVATE")
  set(target prism_${module})
  add_library(${target} ${ARG_SOURCES})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  add_library(Prism::${module} ALIAS ${target})
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_link_libraries(${target} PUBLIC ${ARG_PUBLIC} PRIVATE $<BUILD_INTERFACE:prism_warnings> ${ARG_PRIVATE})
endfunction()
