# Environment fusion (thesis chapter 4): its parameter loaders read YAML with yaml-cpp, which
# cmake/state.cmake already links; the maps export OctoMap trees (liboctomap).
find_package(octomap REQUIRED)
list(APPEND FUSION_CORE_EXTRA_LIBRARIES ${OCTOMAP_LIBRARIES})
list(APPEND FUSION_CORE_EXTRA_INCLUDE_DIRS ${OCTOMAP_INCLUDE_DIRS})
# The default parameters, for the tests, tools and benchmarks (they also take a path):
# sensor models (environment_models.yaml) and maps (environment_map.yaml).
add_compile_definitions(
  FUSION_CORE_ENVIRONMENT_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/environment_models.yaml"
  FUSION_CORE_ENVIRONMENT_MAP_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/environment_map.yaml"
  # The environment nodes' mapping configuration, whose forgetting values map_building_test
  # checks (the ROS adapter's file, read as plain YAML).
  FUSION_NODES_ENVIRONMENT_FUSION_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/../fusion_nodes/config/environment_fusion.yaml")
# The local map's message loop is written to vectorise (bit operations, no selects); GCC's -O2
# cost model does not vectorise it unless asked.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/environment/local_map.cpp
                              PROPERTIES COMPILE_OPTIONS "-ftree-vectorize")
endif()
# map_server images other than PGM (PNG, with or without alpha) are read and the probability
# map is written as a PNG with OpenCV's imgcodecs.
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
list(APPEND FUSION_CORE_EXTRA_LIBRARIES ${OpenCV_LIBRARIES})
list(APPEND FUSION_CORE_EXTRA_INCLUDE_DIRS ${OpenCV_INCLUDE_DIRS})
