# libFuzzer targets for the driver's parsers: the NMEA stream (compass) and the frame
# decoder of each board (motor/encoder, sonar, beacon), each with the board handler behind
# it, and the wheel counter tracker. A stand-alone CMake project (not a catkin package)
# because it must be built with clang: fuzz.sh configures it into build_fuzz/ with ASan +
# UBSan.
cmake_minimum_required(VERSION 3.10)
project(robot_driver_fuzz CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer targets need clang (CXX=clang++)")
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-g -O1 -Wall -Wextra -Werror -fno-omit-frame-pointer
                    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all)
add_link_options(-fsanitize=address,undefined)

get_filename_component(PACKAGE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/.. ABSOLUTE)
include_directories(${PACKAGE_DIR}/include)

# The ROS-free parsing code only: no Boost, no transports (config/ and yaml-cpp for the
# files that also read their configuration).
set(_areas protocol nmea compass encoders sonar timing boards config)
set(PARSER_SOURCES)
foreach(_area ${_areas})
  file(GLOB _sources ${PACKAGE_DIR}/src/${_area}/*.cpp)
  list(FILTER _sources EXCLUDE REGEX "_test\\.cpp$")
  list(APPEND PARSER_SOURCES ${_sources})
endforeach()
add_library(parsers STATIC ${PARSER_SOURCES})
find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
target_link_libraries(parsers yaml-cpp Threads::Threads)

foreach(_target nmea encoder_frames sonar_frames beacon_frames wheel_counter_tracker)
  add_executable(fuzz_${_target} fuzz_${_target}.cpp)
  target_link_libraries(fuzz_${_target} parsers -fsanitize=fuzzer)
endforeach()

# Writes valid sentences and frames as seed corpora.
add_executable(make_seeds make_seeds.cpp)
target_link_libraries(make_seeds parsers)
