cmake_minimum_required(VERSION 3.10)
project(octomap_msgs)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)
# conversions.h is header-only over the OctoMap library (Debian's liboctomap-dev).
find_package(octomap REQUIRED)

add_message_files(FILES Octomap.msg OctomapWithPose.msg)
add_service_files(FILES GetOctomap.srv BoundingBoxQuery.srv)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(
  INCLUDE_DIRS include
  CATKIN_DEPENDS message_runtime std_msgs geometry_msgs
  DEPENDS OCTOMAP)

if(CATKIN_ENABLE_TESTING)
  find_package(roscpp REQUIRED)
  fusion_add_gtest(octomap_msgs_test test/octomap_msgs_test.cpp)
  target_include_directories(octomap_msgs_test PRIVATE include
    ${CATKIN_DEVEL_PREFIX}/include ${roscpp_INCLUDE_DIRS})
  target_include_directories(octomap_msgs_test SYSTEM PRIVATE ${OCTOMAP_INCLUDE_DIRS})
  target_link_libraries(octomap_msgs_test ${roscpp_LIBRARIES} ${OCTOMAP_LIBRARIES})
  add_dependencies(octomap_msgs_test ${PROJECT_NAME}_generate_messages_cpp)
endif()

install(DIRECTORY include/octomap_msgs DESTINATION ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
