# Builds libjerkplan with cargo (release) and provides it to CMake projects,
# two ways (README.md):
#
#   installed:  cmake -S crates/jerkplan-c -B build && cmake --build build
#               cmake --install build --prefix /opt/jerkplan
#               then find_package(jerkplan REQUIRED) in the consumer;
#   in-tree:    add_subdirectory(path/to/crates/jerkplan-c) in the consumer.
#
# Either way the consumer links the imported target jerkplan::jerkplan (the
# static library unless JERKPLAN_USE_SHARED is ON; jerkplan::static and
# jerkplan::shared are there too). A pkg-config file jerkplan.pc is
# installed beside the package config.
cmake_minimum_required(VERSION 3.16)

# The version is the workspace's (root Cargo.toml, [workspace.package]).
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/../../Cargo.toml" _jerkplan_version_line
     REGEX "^version = \"[0-9]+\\.[0-9]+\\.[0-9]+\"" LIMIT_COUNT 1)
string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" _jerkplan_version "${_jerkplan_version_line}")

project(jerkplan VERSION ${_jerkplan_version} LANGUAGES C)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_program(JERKPLAN_CARGO cargo)
if(NOT JERKPLAN_CARGO)
  message(FATAL_ERROR "jerkplan: cargo not found (install Rust, or set JERKPLAN_CARGO)")
endif()

if(DEFINED ENV{CARGO_TARGET_DIR} AND NOT "$ENV{CARGO_TARGET_DIR}" STREQUAL "")
  set(_jerkplan_default_target_dir "$ENV{CARGO_TARGET_DIR}")
else()
  set(_jerkplan_default_target_dir "${CMAKE_CURRENT_BINARY_DIR}/cargo")
endif()
set(JERKPLAN_CARGO_TARGET_DIR "${_jerkplan_default_target_dir}" CACHE PATH
    "cargo's target directory for the jerkplan build (default: $CARGO_TARGET_DIR, else in the build tree)")
option(JERKPLAN_USE_SHARED "jerkplan::jerkplan links the shared library" OFF)

set(_jerkplan_out "${JERKPLAN_CARGO_TARGET_DIR}/release")
set(_jerkplan_static_name "${CMAKE_STATIC_LIBRARY_PREFIX}jerkplan${CMAKE_STATIC_LIBRARY_SUFFIX}")
set(_jerkplan_shared_name "${CMAKE_SHARED_LIBRARY_PREFIX}jerkplan${CMAKE_SHARED_LIBRARY_SUFFIX}")

# cargo decides what is stale, so the target always runs it.
add_custom_target(jerkplan_cargo ALL
  COMMAND "${CMAKE_COMMAND}" -E env "CARGO_TARGET_DIR=${JERKPLAN_CARGO_TARGET_DIR}"
          "${JERKPLAN_CARGO}" build --release -p jerkplan-c
          --manifest-path "${CMAKE_CURRENT_LIST_DIR}/Cargo.toml"
  BYPRODUCTS "${_jerkplan_out}/${_jerkplan_static_name}" "${_jerkplan_out}/${_jerkplan_shared_name}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_LIST_DIR}"
  USES_TERMINAL
  COMMENT "cargo build --release -p jerkplan-c")

# In-tree targets (for add_subdirectory), from the build outputs.
set(JERKPLAN_INCLUDE_DIR "${CMAKE_CURRENT_LIST_DIR}/include")
set(JERKPLAN_STATIC_LIBRARY "${_jerkplan_out}/${_jerkplan_static_name}")
set(JERKPLAN_SHARED_LIBRARY "${_jerkplan_out}/${_jerkplan_shared_name}")
set(_jerkplan_global GLOBAL)
include("${CMAKE_CURRENT_LIST_DIR}/cmake/jerkplan-targets.cmake")
add_dependencies(jerkplan::static jerkplan_cargo)
add_dependencies(jerkplan::shared jerkplan_cargo)

# Installed package: header, both libraries, CMake config, pkg-config file.
install(FILES "${CMAKE_CURRENT_LIST_DIR}/include/jerkplan.h"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
install(FILES "${JERKPLAN_STATIC_LIBRARY}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(PROGRAMS "${JERKPLAN_SHARED_LIBRARY}" DESTINATION "${CMAKE_INSTALL_LIBDIR}")

set(_jerkplan_cmake_dir "${CMAKE_INSTALL_LIBDIR}/cmake/jerkplan")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/cmake/jerkplanConfig.cmake.in"
  "${CMAKE_CURRENT_BINARY_DIR}/jerkplanConfig.cmake"
  INSTALL_DESTINATION "${_jerkplan_cmake_dir}"
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR CMAKE_INSTALL_LIBDIR)
write_basic_package_version_file(
  "${CMAKE_CURRENT_BINARY_DIR}/jerkplanConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
          "${CMAKE_CURRENT_BINARY_DIR}/jerkplanConfig.cmake"
          "${CMAKE_CURRENT_BINARY_DIR}/jerkplanConfigVersion.cmake"
          "${CMAKE_CURRENT_LIST_DIR}/cmake/jerkplan-targets.cmake"
        DESTINATION "${_jerkplan_cmake_dir}")

# Relocatable: the prefix is found from the .pc file's own place.
file(RELATIVE_PATH _jerkplan_pc_to_prefix
     "${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "${CMAKE_INSTALL_PREFIX}")
string(REGEX REPLACE "/$" "" _jerkplan_pc_to_prefix "${_jerkplan_pc_to_prefix}")
configure_file("${CMAKE_CURRENT_LIST_DIR}/cmake/jerkplan.pc.in"
               "${CMAKE_CURRENT_BINARY_DIR}/jerkplan.pc" @ONLY)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/jerkplan.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
