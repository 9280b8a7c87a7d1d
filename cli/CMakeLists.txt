# The subcommands as a library (so tests can call them), and the thin executable.
add_library(prism_cli
  command_line.cpp
  command_preamble.cpp
  diagnostics_output.cpp
  variants_report.cpp
  commands/variants_command.cpp
  commands/compile_command.cpp
  commands/reflect_command.cpp
  commands/render_command.cpp
  commands/embed_command.cpp
  commands/collect_command.cpp
  commands/validate_command.cpp
  commands/subcommands.cpp
)
target_include_directories(prism_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(prism_cli PUBLIC prism_compiler prism_runtime prism_validation nlohmann_json::nlohmann_json PRIVATE prism_warnings)

add_executable(prism main.cpp)
target_compile_definitions(prism PRIVATE PRISM_VERSION="${PROJECT_VERSION}")
target_link_libraries(prism PRIVATE prism_cli prism_warnings)
add_executable(Prism::prism ALIAS prism)
