# Settings shared by every package of the workspace; each package includes this file with
#   include(${CMAKE_CURRENT_SOURCE_DIR}/../../cmake/fusion_project.cmake)
# It works the same under catkin_make and colcon, which both build from this source tree.

if(NOT CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
# RelWithDebInfo with line tables only (-g1): backtraces, sanitizer reports and profiles
# keep file:line, and the build compiles 20-30 % faster than with full -g (ROS headers
# make large debug sections). -DFUSION_FULL_DEBUG_INFO=ON restores -g, for a debugger.
option(FUSION_FULL_DEBUG_INFO "RelWithDebInfo with full -g instead of -g1" OFF)
if(NOT FUSION_FULL_DEBUG_INFO)
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O2 -g1 -DNDEBUG")
endif()

# Project code must build without warnings; ROS and Eigen are system headers, so they are
# not subject to -Werror.
add_compile_options(-Wall -Wextra -Werror)

# scripts/test.sh --sanitize sets this; it builds everything with ASan and UBSan in a
# separate build space (build_sanitize/).
option(FUSION_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(FUSION_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# fusion_add_pytest(<test file or directory>)
# Runs pytest with the system interpreter (the one that has the ROS Python modules) and
# writes a JUnit file that catkin_test_results counts like any gtest or rostest result.
function(fusion_add_pytest path)
  if(NOT CATKIN_ENABLE_TESTING)
    return()
  endif()
  get_filename_component(_abs "${path}" ABSOLUTE)
  get_filename_component(_name "${path}" NAME_WE)
  set(_xml "pytest-${_name}.xml")
  catkin_run_tests_target("pytest" ${_name} ${_xml}
    COMMAND "/usr/bin/python3 -m pytest -q -p no:cacheprovider ${_abs} --junitxml=${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/${_xml}"
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
endfunction()

# fusion_add_gtest(<target> <sources>...)
# catkin_add_gtest plus gtest's main(), so test files contain only tests. Nothing (and no
# target) when testing is off (-DCATKIN_ENABLE_TESTING=OFF, the colcon check of test.sh).
function(fusion_add_gtest target)
  if(NOT CATKIN_ENABLE_TESTING)
    return()
  endif()
  catkin_add_gtest(${target} ${ARGN})
  if(TARGET ${target})
    if(TARGET GTest::gtest_main)
      target_link_libraries(${target} GTest::gtest_main)
    else()
      target_link_libraries(${target} gtest_main)
    endif()
    fusion_precompile_test_headers(${target})
  endif()
endfunction()

# A test executable of several files parses gtest once, as a precompiled header: a test
# file compiles about a third faster (4.0 -> 2.6 s CPU) for one header build (2.9 s).
# Only without ccache (CI): ccache does not cache files that use a precompiled header, and
# a developer's rebuilds are faster from the cache. Every test file includes what it uses,
# so it builds either way.
option(FUSION_PCH "Precompiled gtest header for test executables (when ccache is not used)" ON)
function(fusion_precompile_test_headers target)
  get_target_property(_sources ${target} SOURCES)
  list(LENGTH _sources _count)
  if(FUSION_PCH AND _count GREATER_EQUAL 4 AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
    target_precompile_headers(${target} PRIVATE <gtest/gtest.h> <algorithm> <cmath>
                              <functional> <map> <memory> <string> <vector>)
  endif()
endfunction()

# A developer's rebuilds (and several work trees) share compiled objects through ccache
# when it is installed; FUSION_CCACHE=OFF turns it off. CI machines have no ccache.
option(FUSION_CCACHE "Compile through ccache when it is installed" ON)
find_program(FUSION_CCACHE_PROGRAM ccache)
# CCACHE_DISABLE=1 in the environment of the configure step counts as "no ccache" (as on CI).
if(FUSION_CCACHE AND FUSION_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER
   AND NOT "$ENV{CCACHE_DISABLE}")
  set(CMAKE_CXX_COMPILER_LAUNCHER "${FUSION_CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${FUSION_CCACHE_PROGRAM}")
endif()
