cmake_minimum_required(VERSION 3.10)
project(planner_quadtree)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

set(PLANNER_CATKIN_COMPONENTS
  roscpp nodelet pluginlib actionlib move_base_msgs nav_msgs map_msgs geometry_msgs std_msgs
  std_srvs visualization_msgs diagnostic_msgs octomap_msgs tf2 tf2_ros tf2_geometry_msgs)
find_package(catkin REQUIRED COMPONENTS ${PLANNER_CATKIN_COMPONENTS} message_generation)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(octomap REQUIRED)

add_message_files(FILES Setpoint.msg)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES planner_quadtree_core
  CATKIN_DEPENDS ${PLANNER_CATKIN_COMPONENTS} message_runtime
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

# The ROS side (src/ros/): thin shells around the core, as nodelets (the planner with the
# navigator, and motor control) and as stand-alone nodes running the same classes.
file(GLOB PLANNER_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(FILTER PLANNER_ROS_SOURCES EXCLUDE REGEX "(_test|_node)\\.cpp$")
add_library(planner_quadtree_nodelets ${PLANNER_ROS_SOURCES})
target_include_directories(planner_quadtree_nodelets SYSTEM PRIVATE ${catkin_INCLUDE_DIRS}
  ${OCTOMAP_INCLUDE_DIRS})
target_link_libraries(planner_quadtree_nodelets planner_quadtree_core ${catkin_LIBRARIES}
  ${OCTOMAP_LIBRARIES})
if(TARGET yaml-cpp::yaml-cpp)
  target_link_libraries(planner_quadtree_nodelets yaml-cpp::yaml-cpp)
elseif(TARGET yaml-cpp)
  target_link_libraries(planner_quadtree_nodelets yaml-cpp)
else()
  target_link_libraries(planner_quadtree_nodelets ${YAML_CPP_LIBRARIES})
endif()
add_dependencies(planner_quadtree_nodelets ${catkin_EXPORTED_TARGETS}
  ${PROJECT_NAME}_generate_messages_cpp)
foreach(_node planner motor_control)
  add_executable(${_node}_node src/ros/${_node}_node.cpp)
  target_include_directories(${_node}_node SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(${_node}_node planner_quadtree_nodelets)
endforeach()
if(CATKIN_ENABLE_TESTING)
  # The ROS parameter reading, on parameter trees (no master needed).
  file(GLOB PLANNER_ROS_TESTS CONFIGURE_DEPENDS src/ros/*_test.cpp)
  fusion_add_gtest(planner_quadtree_ros_test ${PLANNER_ROS_TESTS})
  target_include_directories(planner_quadtree_ros_test SYSTEM PRIVATE ${catkin_INCLUDE_DIRS})
  target_link_libraries(planner_quadtree_ros_test planner_quadtree_nodelets)
  target_compile_definitions(planner_quadtree_ros_test PRIVATE
    PLANNER_CONFIG_DIR="${CMAKE_CURRENT_SOURCE_DIR}/config")
endif()

install(TARGETS planner_quadtree_core planner_quadtree_nodelets planner_node motor_control_node
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION}
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/planner_quadtree DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
