# Environment fusion (thesis chapter 4): its parameter loader reads YAML with yaml-cpp, which
# cmake/state.cmake already links. The default parameters, for the tests and tools:
add_compile_definitions(FUSION_CORE_ENVIRONMENT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/environment_models.yaml")
