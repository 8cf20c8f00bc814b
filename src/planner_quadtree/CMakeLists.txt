cmake_minimum_required(VERSION 3.10)
project(planner_quadtree)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES planner_quadtree_core
  DEPENDS EIGEN3)

# The planning core is plain C++17 with no ROS includes, one concept per file under
# src/core/<part>/ (map, quadtree, iterators, roadmap, search, planners, navigation); each
# <concept>_test.cpp beside it goes into the one core test binary. New files need no CMake edit.
file(GLOB_RECURSE PLANNER_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.cpp)
list(FILTER PLANNER_CORE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(planner_quadtree_core ${PLANNER_CORE_SOURCES})
target_include_directories(planner_quadtree_core PUBLIC include)
target_link_libraries(planner_quadtree_core PUBLIC Eigen3::Eigen)
# The parameter loader (src/core/config/) reads config/planner.yaml with yaml-cpp.
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(planner_quadtree_core PRIVATE yaml-cpp::yaml-cpp)
elseif(TARGET yaml-cpp)
  target_link_libraries(planner_quadtree_core PRIVATE yaml-cpp)
else()
  target_link_libraries(planner_quadtree_core PRIVATE ${YAML_CPP_LIBRARIES})
  target_include_directories(planner_quadtree_core SYSTEM PRIVATE ${YAML_CPP_INCLUDE_DIR})
endif()
set_target_properties(planner_quadtree_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(CATKIN_ENABLE_TESTING)
  file(GLOB_RECURSE PLANNER_CORE_TESTS CONFIGURE_DEPENDS src/core/*_test.cpp)
  fusion_add_gtest(planner_quadtree_core_test ${PLANNER_CORE_TESTS})
  target_link_libraries(planner_quadtree_core_test planner_quadtree_core)
  target_compile_definitions(planner_quadtree_core_test PRIVATE
    PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
endif()

# Benchmarks (google-benchmark): benchmark/<name>.cpp -> executable planner_quadtree_bench_<name>.
# They are built, not run, by the tests; scripts/bench.sh runs them and prints the figures.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB PLANNER_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
  foreach(_bench ${PLANNER_BENCHMARKS})
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(planner_quadtree_bench_${_name} ${_bench})
    target_link_libraries(planner_quadtree_bench_${_name} planner_quadtree_core benchmark::benchmark)
  endforeach()
endif()

install(TARGETS planner_quadtree_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/planner_quadtree DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
