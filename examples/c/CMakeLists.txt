# Examples in C++: 01 the thesis §5.2 path, set-points at 1 kHz as CSV; 02
# the same path streamed (way points arriving late).
# Linking jerkplan takes the two lines marked below (README of
# crates/jerkplan-c); configure with -DCMAKE_PREFIX_PATH=<jerkplan install>.
cmake_minimum_required(VERSION 3.16)
project(jerkplan_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(jerkplan REQUIRED)                                  # line 1

add_executable(01_path 01_path.cpp)
target_compile_options(01_path PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(01_path PRIVATE jerkplan::jerkplan)         # line 2

# Example 02 in C++: the same path streamed to a 1 kHz loop, way points late.
add_executable(02_stream 02_stream.cpp)
target_compile_options(02_stream PRIVATE -Wall -Wextra -Wpedantic -Werror)
target_link_libraries(02_stream PRIVATE jerkplan::jerkplan)
