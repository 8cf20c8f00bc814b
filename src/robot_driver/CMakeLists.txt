cmake_minimum_required(VERSION 3.10)
project(robot_driver)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

find_package(catkin REQUIRED COMPONENTS roscpp)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES robot_driver_core
  CATKIN_DEPENDS roscpp)

include_directories(include)
include_directories(SYSTEM ${catkin_INCLUDE_DIRS})

# The board-level code (parsers, protocol, counters) has no ROS dependency.
file(GLOB_RECURSE ROBOT_DRIVER_CORE_SOURCES CONFIGURE_DEPENDS src/encoders/*.cpp)
list(FILTER ROBOT_DRIVER_CORE_SOURCES EXCLUDE REGEX "_test\\.cpp$")
add_library(robot_driver_core ${ROBOT_DRIVER_CORE_SOURCES})
set_target_properties(robot_driver_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

if(CATKIN_ENABLE_TESTING)
  file(GLOB_RECURSE ROBOT_DRIVER_CORE_TESTS CONFIGURE_DEPENDS src/encoders/*_test.cpp)
  fusion_add_gtest(robot_driver_core_test ${ROBOT_DRIVER_CORE_TESTS})
  target_link_libraries(robot_driver_core_test robot_driver_core)
endif()

install(TARGETS robot_driver_core
  ARCHIVE DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION}
  LIBRARY DESTINATION ${CATKIN_PACKAGE_LIB_DESTINATION})
install(DIRECTORY include/robot_driver DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
