# Example 01 in C++: the thesis §5.2 path, set-points at 1 kHz as CSV.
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
