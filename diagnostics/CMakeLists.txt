prism_library(diagnostics
  SOURCES
    src/diagnostic.cpp
    src/json_document.cpp
  PUBLIC nlohmann_json::nlohmann_json)
