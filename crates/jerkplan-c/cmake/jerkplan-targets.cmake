# Defines the imported targets of libjerkplan, from
#   JERKPLAN_INCLUDE_DIR, JERKPLAN_STATIC_LIBRARY, JERKPLAN_SHARED_LIBRARY
# (set by jerkplanConfig.cmake when installed, by CMakeLists.txt in-tree):
#   jerkplan::static    libjerkplan.a and the system libraries Rust's std needs
#   jerkplan::shared    libjerkplan.so
#   jerkplan::jerkplan  one of them (static unless JERKPLAN_USE_SHARED)
if(TARGET jerkplan::jerkplan)
  return()
endif()

find_package(Threads REQUIRED)
# `cargo rustc --crate-type staticlib -- --print native-static-libs` on
# Linux: -lgcc_s -lutil -lrt -lpthread -lm -ldl -lc (gcc_s and c come with
# any C or C++ link).
if(CMAKE_SYSTEM_NAME STREQUAL "Linux")
  set(_jerkplan_system_libs Threads::Threads ${CMAKE_DL_LIBS} m rt util)
elseif(APPLE)
  set(_jerkplan_system_libs "")
else()
  set(_jerkplan_system_libs Threads::Threads ${CMAKE_DL_LIBS} m)
endif()

add_library(jerkplan::static STATIC IMPORTED ${_jerkplan_global})
set_target_properties(jerkplan::static PROPERTIES
  IMPORTED_LOCATION "${JERKPLAN_STATIC_LIBRARY}"
  IMPORTED_LINK_INTERFACE_LANGUAGES "C"
  INTERFACE_INCLUDE_DIRECTORIES "${JERKPLAN_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_jerkplan_system_libs}")

add_library(jerkplan::shared SHARED IMPORTED ${_jerkplan_global})
set_target_properties(jerkplan::shared PROPERTIES
  IMPORTED_LOCATION "${JERKPLAN_SHARED_LIBRARY}"
  IMPORTED_SONAME "${CMAKE_SHARED_LIBRARY_PREFIX}jerkplan${CMAKE_SHARED_LIBRARY_SUFFIX}"
  INTERFACE_INCLUDE_DIRECTORIES "${JERKPLAN_INCLUDE_DIR}")

add_library(jerkplan::jerkplan INTERFACE IMPORTED ${_jerkplan_global})
if(JERKPLAN_USE_SHARED)
  set_target_properties(jerkplan::jerkplan PROPERTIES INTERFACE_LINK_LIBRARIES jerkplan::shared)
else()
  set_target_properties(jerkplan::jerkplan PROPERTIES INTERFACE_LINK_LIBRARIES jerkplan::static)
endif()
