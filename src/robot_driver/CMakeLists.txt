cmake_minimum_required(VERSION 3.10)
project(robot_driver)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

set(ROBOT_DRIVER_CATKIN_COMPONENTS
  roscpp nodelet pluginlib fusion_msgs sensor_msgs nav_msgs geometry_msgs diagnostic_msgs
  diagnostic_updater tf2_ros)
find_package(catkin REQUIRED COMPONENTS ${ROBOT_DRIVER_CATKIN_COMPONENTS})
find_package(Boost REQUIRED COMPONENTS system)
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES robot_driver_core robot_driver_emulation
  CATKIN_DEPENDS ${ROBOT_DRIVER_CATKIN_COMPONENTS}
  DEPENDS Boost)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})

# Board-level code (protocol, NMEA, counters, odometry, timing, transports): no ROS.
set(ROBOT_DRIVER_CORE_AREAS protocol nmea compass encoders sonar timing config boards transport)
set(ROBOT_DRIVER_CORE_SOURCES)
set(ROBOT_DRIVER_CORE_TESTS)
foreach(_area ${ROBOT_DRIVER_CORE_AREAS})
  file(GLOB _sources CONFIGURE_DEPENDS src/${_area}/*.cpp)
  set(_tests ${_sources})
  list(FILTER _sources EXCLUDE REGEX "_test\\.cpp$")
  list(FILTER _tests INCLUDE REGEX "_test\\.cpp$")
  list(APPEND ROBOT_DRIVER_CORE_SOURCES ${_sources})
  list(APPEND ROBOT_DRIVER_CORE_TESTS ${_tests})
endforeach()
add_library(robot_driver_core ${ROBOT_DRIVER_CORE_SOURCES})
set_target_properties(robot_driver_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(robot_driver_core ${Boost_LIBRARIES} yaml-cpp Threads::Threads)

# The board emulators (ptys speaking the boards' bytes), for the simulator and the tests.
file(GLOB ROBOT_DRIVER_EMULATION_SOURCES CONFIGURE_DEPENDS src/emulation/*.cpp)
set(ROBOT_DRIVER_EMULATION_TESTS ${ROBOT_DRIVER_EMULATION_SOURCES})
list(FILTER ROBOT_DRIVER_EMULATION_SOURCES EXCLUDE REGEX "_test\\.cpp$")
list(FILTER ROBOT_DRIVER_EMULATION_TESTS INCLUDE REGEX "_test\\.cpp$")
add_library(robot_driver_emulation ${ROBOT_DRIVER_EMULATION_SOURCES})
set_target_properties(robot_driver_emulation PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_link_libraries(robot_driver_emulation robot_driver_core util)

# Bench tool: the emulators on ptys, replaying scripted readings (rosrun robot_driver board_emulators).
add_executable(board_emulators src/tools/board_emulators_main.cpp)
target_link_libraries(board_emulators robot_driver_emulation)

# The NMEA parser on stdin (for compass logs, and the differential test against pynmea2).
add_executable(nmea_parse src/tools/nmea_parse_main.cpp)
target_link_libraries(nmea_parse robot_driver_core)

# Benchmarks (google-benchmark): benchmark/<name>.cpp -> robot_driver_bench_<name>.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB ROBOT_DRIVER_BENCHMARKS CONFIGURE_DEPENDS benchmark/*.cpp)
  foreach(_bench ${ROBOT_DRIVER_BENCHMARKS})
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(robot_driver_bench_${_name} ${_bench})
    target_link_libraries(robot_driver_bench_${_name} robot_driver_core benchmark::benchmark)
  endforeach()
endif()

# The ROS adapter: the driver as a nodelet and as a node.
file(GLOB ROBOT_DRIVER_ROS_SOURCES CONFIGURE_DEPENDS src/ros/*.cpp)
list(FILTER ROBOT_DRIVER_ROS_SOURCES EXCLUDE REGEX "(_test|_node)\\.cpp$")
add_library(robot_driver_nodelet ${ROBOT_DRIVER_ROS_SOURCES})
target_link_libraries(robot_driver_nodelet robot_driver_core ${catkin_LIBRARIES})
add_dependencies(robot_driver_nodelet ${catkin_EXPORTED_TARGETS})
add_executable(robot_driver_node src/ros/driver_node.cpp)
target_link_libraries(robot_driver_node robot_driver_nodelet)

if(CATKIN_ENABLE_TESTING)
  # The transport tests need ptys, which the emulation library makes.
  set(ROBOT_DRIVER_TRANSPORT_TESTS ${ROBOT_DRIVER_CORE_TESTS})
  list(FILTER ROBOT_DRIVER_TRANSPORT_TESTS INCLUDE REGEX "/transport/")
  list(FILTER ROBOT_DRIVER_CORE_TESTS EXCLUDE REGEX "/transport/")
  list(APPEND ROBOT_DRIVER_EMULATION_TESTS ${ROBOT_DRIVER_TRANSPORT_TESTS})
  fusion_add_gtest(robot_driver_core_test ${ROBOT_DRIVER_CORE_TESTS})
  target_link_libraries(robot_driver_core_test robot_driver_core)
  target_compile_definitions(robot_driver_core_test PRIVATE
    ROBOT_DRIVER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  # The ROS parameter reading, on parameter trees (no master needed).
  file(GLOB ROBOT_DRIVER_ROS_TESTS CONFIGURE_DEPENDS src/ros/*_test.cpp)
  fusion_add_gtest(robot_driver_ros_test ${ROBOT_DRIVER_ROS_TESTS})
  target_link_libraries(robot_driver_ros_test robot_driver_nodelet)
  target_compile_definitions(robot_driver_ros_test PRIVATE
    ROBOT_DRIVER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  fusion_add_gtest(robot_driver_emulation_test ${ROBOT_DRIVER_EMULATION_TESTS})
  target_link_libraries(robot_driver_emulation_test robot_driver_emulation)
  target_compile_definitions(robot_driver_emulation_test PRIVATE
    ROBOT_DRIVER_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")

  # The test node of the workspace's rostest test/robot_driver_emulated.test.
  find_package(rostest REQUIRED)
  catkin_add_executable_with_gtest(emulated_driver_test test/emulated_driver_test.cpp
    EXCLUDE_FROM_ALL)
  target_link_libraries(emulated_driver_test robot_driver_emulation ${catkin_LIBRARIES})
  add_dependencies(emulated_driver_test ${catkin_EXPORTED_TARGETS})
  add_dependencies(tests emulated_driver_test)  # built by `make tests`, before run_tests

  # The NMEA parser against python3-nmea2 on a corpus of valid and corrupted sentences.
  fusion_add_pytest(test/nmea_differential_test.py)
  # The URDF generator on both layouts (robot.yaml, robot_sim's ring8.yaml).
  fusion_add_pytest(scripts/tests)
endif()

install(TARGETS robot_driver_core robot_driver_emulation robot_driver_nodelet robot_driver_node
  board_emulators nmea_parse
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(FILES nodelet_plugins.xml DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(DIRECTORY config doc launch DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
# The URDF generator, where launch files find it: $(find robot_driver)/scripts/robot_urdf.py.
install(PROGRAMS scripts/robot_urdf.py DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION}/scripts)
install(DIRECTORY include/robot_driver DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
