find_package(glslang CONFIG REQUIRED)
find_package(SPIRV-Tools CONFIG REQUIRED)
find_package(SPIRV-Tools-opt CONFIG REQUIRED)
find_package(spirv_cross_core CONFIG REQUIRED)
find_package(spirv_cross_glsl CONFIG REQUIRED)
find_package(spirv_cross_hlsl CONFIG REQUIRED)
find_package(spirv_cross_msl CONFIG REQUIRED)
find_package(Threads REQUIRED)
# The remote cache's HTTP client (compiler/remote_cache.h).
find_package(CURL REQUIRED)

# The Unity compiler profiles, built in (compiler/unity_profile.h).
set(PRISM_PROFILE_FILES unity-5.4.profile unity-2022.3.profile)
set(PRISM_BUILTIN_PROFILES "")
foreach(profile IN LISTS PRISM_PROFILE_FILES)
  set(path ${CMAKE_CURRENT_SOURCE_DIR}/profiles/${profile})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  file(READ ${path} text)
  string(APPEND PRISM_BUILTIN_PROFILES "      {\"${profile}\", R\"prism_profile(${text})prism_profile\"},\n")
endforeach()
configure_file(src/builtin_profiles.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_profiles.cpp @ONLY)

prism_library(compiler
  SOURCES
    src/shaderlab/lexer.cpp
    src/shaderlab/parser.cpp
    src/shaderlab/fixed_function.cpp
    src/shaderlab/pragma_scanner.cpp
    src/surface/surface_pragma.cpp
    src/surface/surface_analysis.cpp
    src/surface/surface_generator.cpp
    src/surface/surface_passes.cpp
    src/shader_variants.cpp
    src/depfile.cpp
    src/manifest_blobs.cpp
    src/source_files.cpp
    src/program_pragmas.cpp
    src/pragma_conditions.cpp
    src/glslang_frontend.cpp
    src/macro_expansion_bound.cpp
    src/optional_declarations.cpp
    src/spirv_tools.cpp
    src/reflection.cpp
    src/compile_cache.cpp
    src/http_client.cpp
    src/remote_cache.cpp
    src/compile_options.cpp
    src/unity_profile.cpp
    ${CMAKE_CURRENT_BINARY_DIR}/builtin_profiles.cpp
    src/compile_pipeline.cpp
    src/build_graph.cpp
    src/build_trace.cpp
    src/task_pool.cpp
    src/build_key.cpp
    src/build_stamp.cpp
    src/build_record.cpp
    src/file_records.cpp
    src/stored_warnings.cpp
    src/pipeline/parse_and_expand.cpp
    src/pipeline/pass_program.cpp
    src/pipeline/unity_defines.cpp
    src/pipeline/glslang_compat.cpp
    src/pipeline/stage_jobs.cpp
    src/pipeline/preprocess_stages.cpp
    src/pipeline/reported_once.cpp
    src/pipeline/dedupe_programs.cpp
    src/pipeline/compile_programs.cpp
    src/pipeline/link_stages.cpp
    src/pipeline/blobs.cpp
    src/pipeline/assemble_manifest.cpp
    src/pipeline/emit_sources.cpp
    src/variant_collection.cpp
    src/variant_stripping.cpp
  PUBLIC prism_manifest prism_variants prism_io prism_diagnostics nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE glslang::glslang
          glslang::SPIRV
          glslang::glslang-default-resource-limits
          glslang::HLSL
          SPIRV-Tools-opt
          SPIRV-Tools-static
          spirv-cross-glsl
          spirv-cross-hlsl
          spirv-cross-msl
          spirv-cross-core
          CURL::libcurl)
target_compile_definitions(prism_compiler PRIVATE
  ENABLE_HLSL
  PRISM_VERSION="${PROJECT_VERSION}")
