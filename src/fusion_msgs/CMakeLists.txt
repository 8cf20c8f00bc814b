cmake_minimum_required(VERSION 3.10)
project(fusion_msgs)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

find_package(catkin REQUIRED COMPONENTS message_generation std_msgs geometry_msgs)

add_message_files(FILES
  BeaconRange.msg
  CellEvidence.msg
  CompassHeading.msg
  FaultState.msg
  InformationContribution.msg
  LinkState.msg
  NodeAccounting.msg
  NodeEstimate.msg
  OdometryIncrement.msg
  PeerCounters.msg
  SensorFault.msg
  SensorStatus.msg
  WheelTicks.msg
)
add_service_files(FILES
  GetAccounting.srv
  SaveMap.srv
  SensorCommand.srv
  SetPose.srv
  SetSonarMode.srv
  TurretCommand.srv
)
generate_messages(DEPENDENCIES std_msgs geometry_msgs)

catkin_package(CATKIN_DEPENDS message_runtime std_msgs geometry_msgs)

if(CATKIN_ENABLE_TESTING)
  find_package(roscpp REQUIRED)
  fusion_add_gtest(fusion_msgs_serialization_test test/serialization_test.cpp)
  target_include_directories(fusion_msgs_serialization_test PRIVATE
    ${CATKIN_DEVEL_PREFIX}/include ${roscpp_INCLUDE_DIRS})
  target_link_libraries(fusion_msgs_serialization_test ${roscpp_LIBRARIES})
  add_dependencies(fusion_msgs_serialization_test ${PROJECT_NAME}_generate_messages_cpp)
endif()
