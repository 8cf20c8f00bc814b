cmake_minimum_required(VERSION 3.10)
project(fusion_nodes)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

set(FUSION_NODES_CATKIN_COMPONENTS
  fusion_core fusion_msgs octomap_msgs roscpp nodelet pluginlib geometry_msgs sensor_msgs
  nav_msgs map_msgs diagnostic_updater tf2 tf2_ros tf2_geometry_msgs robot_driver std_msgs
  std_srvs rosbag tf2_msgs)
find_package(catkin REQUIRED COMPONENTS ${FUSION_NODES_CATKIN_COMPONENTS})
find_package(Eigen3 REQUIRED NO_MODULE)
# The environment fusion's OctoMap output and its PNG map image.
find_package(octomap REQUIRED)
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
# The beacon sensor reads the robot description and the world's beacons file.
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES fusion_nodes_conversions fusion_nodes_state_node fusion_nodes_state_offline
  CATKIN_DEPENDS ${FUSION_NODES_CATKIN_COMPONENTS})

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${OCTOMAP_INCLUDE_DIRS} ${OpenCV_INCLUDE_DIRS})

# Message <-> fusion_core conversions and the state nodes' filter layer (src/state), shared by
# the nodelets and tested on their own.
file(GLOB FUSION_NODES_CONVERSIONS CONFIGURE_DEPENDS src/conversions/*.cpp src/state/*.cpp)
list(FILTER FUSION_NODES_CONVERSIONS EXCLUDE REGEX "_test\\.cpp$")
add_library(fusion_nodes_conversions ${FUSION_NODES_CONVERSIONS})
target_link_libraries(fusion_nodes_conversions ${catkin_LIBRARIES} ${OCTOMAP_LIBRARIES}
  Eigen3::Eigen yaml-cpp)
add_dependencies(fusion_nodes_conversions ${catkin_EXPORTED_TARGETS})

# The state-fusion node (one per logical sensor): a class shared by its nodelet and its
# stand-alone executable, and the logical-sensor plugins it loads (state_sensor_plugins.xml).
file(GLOB FUSION_NODES_STATE_NODE CONFIGURE_DEPENDS src/state_node/*.cpp)
list(FILTER FUSION_NODES_STATE_NODE EXCLUDE REGEX "(_test|_main)\\.cpp$")
add_library(fusion_nodes_state_node ${FUSION_NODES_STATE_NODE})
target_link_libraries(fusion_nodes_state_node fusion_nodes_conversions ${catkin_LIBRARIES})
add_dependencies(fusion_nodes_state_node ${catkin_EXPORTED_TARGETS})
add_executable(state_fusion_node src/state_node/state_fusion_node_main.cpp)
target_link_libraries(state_fusion_node fusion_nodes_state_node)
file(GLOB FUSION_NODES_STATE_SENSORS CONFIGURE_DEPENDS src/sensors/*.cpp)
list(FILTER FUSION_NODES_STATE_SENSORS EXCLUDE REGEX "_test\\.cpp$")
add_library(fusion_nodes_state_sensors ${FUSION_NODES_STATE_SENSORS})
target_link_libraries(fusion_nodes_state_sensors fusion_nodes_conversions ${catkin_LIBRARIES})
add_dependencies(fusion_nodes_state_sensors ${catkin_EXPORTED_TARGETS})

# The offline bag tool (src/offline): the same nodes and selector output fed from a bag.
add_library(fusion_nodes_state_offline src/offline/state_offline.cpp src/offline/synthetic_bag.cpp)
target_link_libraries(fusion_nodes_state_offline fusion_nodes_state_node ${catkin_LIBRARIES})
add_dependencies(fusion_nodes_state_offline ${catkin_EXPORTED_TARGETS})
add_executable(fusion_state_offline src/offline/state_offline_main.cpp)
target_link_libraries(fusion_state_offline fusion_nodes_state_offline)

# Benchmarks (google-benchmark): benchmark/<name>.cpp -> executable fusion_nodes_bench_<name>,
# run by scripts/bench.sh.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB FUSION_NODES_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
  foreach(_bench ${FUSION_NODES_BENCHMARKS})
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(fusion_nodes_bench_${_name} ${_bench})
    target_link_libraries(fusion_nodes_bench_${_name} fusion_nodes_state_offline
      benchmark::benchmark)
    target_compile_definitions(fusion_nodes_bench_${_name} PRIVATE
      FUSION_NODES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endforeach()
endif()

# Every src/nodelets/*.cpp is one nodelet; all of them live in one plugin library.
file(GLOB FUSION_NODES_NODELETS CONFIGURE_DEPENDS src/nodelets/*.cpp)
list(FILTER FUSION_NODES_NODELETS EXCLUDE REGEX "_test\\.cpp$")
add_library(fusion_nodes_nodelets ${FUSION_NODES_NODELETS})
target_link_libraries(fusion_nodes_nodelets fusion_nodes_conversions fusion_nodes_state_node
  ${catkin_LIBRARIES}
  ${OCTOMAP_LIBRARIES} ${OpenCV_LIBRARIES})
add_dependencies(fusion_nodes_nodelets ${catkin_EXPORTED_TARGETS})

if(CATKIN_ENABLE_TESTING)
  file(GLOB FUSION_NODES_TESTS CONFIGURE_DEPENDS src/*/*_test.cpp)
  list(FILTER FUSION_NODES_TESTS EXCLUDE REGEX "/src/offline/")
  fusion_add_gtest(fusion_nodes_test ${FUSION_NODES_TESTS})
  target_link_libraries(fusion_nodes_test fusion_nodes_conversions ${catkin_LIBRARIES})
  # The offline tool's tests load the sensor plugins (pluginlib) and write bags in /tmp.
  file(GLOB FUSION_NODES_OFFLINE_TESTS CONFIGURE_DEPENDS src/offline/*_test.cpp)
  fusion_add_gtest(fusion_nodes_offline_test ${FUSION_NODES_OFFLINE_TESTS})
  target_link_libraries(fusion_nodes_offline_test fusion_nodes_state_offline ${catkin_LIBRARIES})
  target_compile_definitions(fusion_nodes_offline_test PRIVATE
    FUSION_NODES_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
endif()

install(TARGETS fusion_nodes_conversions fusion_nodes_nodelets fusion_nodes_state_node
  fusion_nodes_state_sensors state_fusion_node fusion_nodes_state_offline fusion_state_offline
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY include/fusion_nodes DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
install(FILES nodelet_plugins.xml state_sensor_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
