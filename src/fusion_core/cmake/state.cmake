# State fusion (thesis chapter 3): the parameter loader reads YAML with yaml-cpp.
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  list(APPEND FUSION_CORE_EXTRA_LIBRARIES yaml-cpp::yaml-cpp)
elseif(TARGET yaml-cpp)
  list(APPEND FUSION_CORE_EXTRA_LIBRARIES yaml-cpp)
else()
  list(APPEND FUSION_CORE_EXTRA_LIBRARIES ${YAML_CPP_LIBRARIES})
  list(APPEND FUSION_CORE_EXTRA_INCLUDE_DIRS ${YAML_CPP_INCLUDE_DIR})
endif()
# The default parameters, for the tests and tools (they also take a path).
add_compile_definitions(FUSION_CORE_STATE_CONFIG="${CMAKE_CURRENT_SOURCE_DIR}/config/state_fusion.yaml")
# GNSS fixes to a local ENU frame (Debian libgeographiclib-dev, in scripts/setup.sh).
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)
list(APPEND FUSION_CORE_EXTRA_LIBRARIES ${GeographicLib_LIBRARIES})
list(APPEND FUSION_CORE_EXTRA_INCLUDE_DIRS ${GeographicLib_INCLUDE_DIRS})
