cmake_minimum_required(VERSION 3.10)
project(fusion_bringup)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

find_package(catkin REQUIRED)
catkin_package()

# The workspace keeps launch files, rviz configurations and integration tests at its top
# level; this package is their catkin home.
get_filename_component(FUSION_WORKSPACE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../.. ABSOLUTE)
set(FUSION_TEST_DIR ${FUSION_WORKSPACE_DIR}/test)

# Test nodes (test/*.py) are linked into the devel space so that rostest finds them as
# executables of this package.
set(_bin_dir ${CATKIN_DEVEL_PREFIX}/${CATKIN_PACKAGE_BIN_DESTINATION})
file(MAKE_DIRECTORY ${_bin_dir})
file(GLOB FUSION_TEST_NODES CONFIGURE_DEPENDS ${FUSION_TEST_DIR}/*.py)
foreach(_node ${FUSION_TEST_NODES})
  get_filename_component(_name ${_node} NAME)
  file(CREATE_LINK ${_node} ${_bin_dir}/${_name} SYMBOLIC)
endforeach()

if(CATKIN_ENABLE_TESTING)
  find_package(rostest REQUIRED)
  file(GLOB FUSION_ROSTESTS CONFIGURE_DEPENDS ${FUSION_TEST_DIR}/*.test)
  foreach(_test ${FUSION_ROSTESTS})
    add_rostest(${_test})
  endforeach()
endif()

install(DIRECTORY ${FUSION_WORKSPACE_DIR}/launch ${FUSION_WORKSPACE_DIR}/rviz
  DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
install(PROGRAMS ${FUSION_TEST_NODES} DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

# Python unit tests of the workspace scripts (test summary, format check).
fusion_add_pytest(${FUSION_WORKSPACE_DIR}/scripts/tests)
