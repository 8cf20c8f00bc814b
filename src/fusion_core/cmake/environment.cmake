# Environment fusion (thesis chapter 4): the maps export OctoMap trees (liboctomap).
find_package(octomap REQUIRED)
list(APPEND FUSION_CORE_EXTRA_LIBRARIES ${OCTOMAP_LIBRARIES})
list(APPEND FUSION_CORE_EXTRA_INCLUDE_DIRS ${OCTOMAP_INCLUDE_DIRS})
# The default parameters, for the tests, tools and benchmark (they also take a path).
add_compile_definitions(
  FUSION_CORE_ENVIRONMENT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/environment_map.yaml")
