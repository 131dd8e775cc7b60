# Examples in C++, numbered as the Python and Rust ones: 01 one thesis §5.1
# segment; 02 the thesis §5.2 path, set-points at 1 kHz as CSV; 03 the same
# path streamed (way points arriving late); 06 its way points passed exactly,
# offline and streamed.
# Linking jerkplan takes the two lines marked below (README of
# crates/jerkplan-c); configure with -DCMAKE_PREFIX_PATH=<jerkplan install>.
cmake_minimum_required(VERSION 3.16)
project(jerkplan_examples LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(jerkplan REQUIRED)                                  # line 1

foreach(example 01_segment 02_path 03_stream 06_through)
  add_executable(${example} ${example}.cpp)
  target_compile_options(${example} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(${example} PRIVATE jerkplan::jerkplan)   # line 2
endforeach()
