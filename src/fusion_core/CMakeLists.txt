cmake_minimum_required(VERSION 3.10)
project(fusion_core)
include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)

# fusion_core has no ROS dependency. catkin is only its packaging: without catkin it builds
# as a plain CMake project (cmake -S src/fusion_core -B build) with the same tests.
find_package(catkin QUIET)
find_package(Eigen3 REQUIRED NO_MODULE)

# One concept per file: every src/<area>/<concept>.cpp goes into the library, and every
# src/<area>/<concept>_test.cpp into that area's gtest binary. New files need no CMake edit.
file(GLOB_RECURSE FUSION_CORE_ALL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
set(FUSION_CORE_SOURCES)
set(FUSION_CORE_TEST_AREAS)
foreach(_file ${FUSION_CORE_ALL_SOURCES})
  if(_file MATCHES "_test\\.cpp$")
    file(RELATIVE_PATH _rel ${CMAKE_CURRENT_SOURCE_DIR}/src ${_file})
    string(REGEX REPLACE "/.*" "" _area ${_rel})
    list(APPEND FUSION_CORE_TESTS_${_area} ${_file})
    list(APPEND FUSION_CORE_TEST_AREAS ${_area})
  else()
    list(APPEND FUSION_CORE_SOURCES ${_file})
  endif()
endforeach()
list(REMOVE_DUPLICATES FUSION_CORE_TEST_AREAS)

# Extra libraries an area needs are listed in cmake/<area>.cmake (optional), which may set
# FUSION_CORE_EXTRA_LIBRARIES and FUSION_CORE_EXTRA_INCLUDE_DIRS.
set(FUSION_CORE_EXTRA_LIBRARIES)
set(FUSION_CORE_EXTRA_INCLUDE_DIRS)
file(GLOB FUSION_CORE_AREA_CMAKE CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/*.cmake)
foreach(_cmake ${FUSION_CORE_AREA_CMAKE})
  include(${_cmake})
endforeach()

if(catkin_FOUND)
  catkin_package(
    INCLUDE_DIRS include
    LIBRARIES fusion_core
    DEPENDS EIGEN3)
endif()

add_library(fusion_core ${FUSION_CORE_SOURCES})
target_include_directories(fusion_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_include_directories(fusion_core SYSTEM PUBLIC ${FUSION_CORE_EXTRA_INCLUDE_DIRS})
target_link_libraries(fusion_core PUBLIC Eigen3::Eigen ${FUSION_CORE_EXTRA_LIBRARIES})
set_target_properties(fusion_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Command-line tools: tools/<name>.cpp -> executable fusion_core_<name>.
file(GLOB FUSION_CORE_TOOLS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*.cpp)
foreach(_tool ${FUSION_CORE_TOOLS})
  get_filename_component(_name ${_tool} NAME_WE)
  add_executable(fusion_core_${_name} ${_tool})
  target_link_libraries(fusion_core_${_name} fusion_core)
endforeach()

# Benchmarks (google-benchmark): benchmark/<name>.cpp -> executable fusion_core_bench_<name>.
# They are built, not run, by the tests; scripts/bench.sh runs them and prints the figures.
find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB FUSION_CORE_BENCHMARKS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/*.cpp)
  foreach(_bench ${FUSION_CORE_BENCHMARKS})
    get_filename_component(_name ${_bench} NAME_WE)
    add_executable(fusion_core_bench_${_name} ${_bench})
    target_link_libraries(fusion_core_bench_${_name} fusion_core benchmark::benchmark)
  endforeach()
endif()

foreach(_area ${FUSION_CORE_TEST_AREAS})
  set(_target fusion_core_${_area}_test)
  if(catkin_FOUND)
    fusion_add_gtest(${_target} ${FUSION_CORE_TESTS_${_area}})
    if(TARGET ${_target})
      target_link_libraries(${_target} fusion_core)
    endif()
  else()
    find_package(GTest REQUIRED)
    enable_testing()
    add_executable(${_target} ${FUSION_CORE_TESTS_${_area}})
    target_link_libraries(${_target} fusion_core GTest::gtest_main)
    add_test(NAME ${_target} COMMAND ${_target})
  endif()
endforeach()

if(catkin_FOUND)
  set(_destination_lib ${CATKIN_PACKAGE_LIB_DESTINATION})
  set(_destination_bin ${CATKIN_PACKAGE_BIN_DESTINATION})
  set(_destination_include ${CATKIN_GLOBAL_INCLUDE_DESTINATION})
else()
  set(_destination_lib lib)
  set(_destination_bin bin)
  set(_destination_include include)
endif()
install(TARGETS fusion_core ARCHIVE DESTINATION ${_destination_lib}
        LIBRARY DESTINATION ${_destination_lib} RUNTIME DESTINATION ${_destination_bin})
install(DIRECTORY include/fusion_core DESTINATION ${_destination_include})
