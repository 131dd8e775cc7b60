# The C tests (test_errors.c, test_motion.c, test_through.c, test_tube.c, test_tube_stream.c) against the installed package (find_package), twice: linked
# statically (jerkplan::static) and dynamically (jerkplan::shared).
# run_c_tests.sh configures it with CMAKE_PREFIX_PATH at the install.
cmake_minimum_required(VERSION 3.16)
project(jerkplan_c_tests LANGUAGES C)

find_package(jerkplan REQUIRED)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)

enable_testing()
foreach(kind static shared)
  add_executable(test_errors_${kind} test_errors.c)
  target_compile_options(test_errors_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(test_errors_${kind} PRIVATE jerkplan::${kind} m)
  add_test(NAME test_errors_${kind} COMMAND test_errors_${kind})
  add_executable(test_motion_${kind} test_motion.c)
  target_compile_options(test_motion_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(test_motion_${kind} PRIVATE jerkplan::${kind} m)
  add_test(NAME test_motion_${kind} COMMAND test_motion_${kind})
  add_executable(test_through_${kind} test_through.c)
  target_compile_options(test_through_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(test_through_${kind} PRIVATE jerkplan::${kind} m)
  add_test(NAME test_through_${kind} COMMAND test_through_${kind})
  add_executable(test_tube_${kind} test_tube.c)
  target_compile_options(test_tube_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(test_tube_${kind} PRIVATE jerkplan::${kind} m)
  add_test(NAME test_tube_${kind} COMMAND test_tube_${kind})
  add_executable(test_tube_stream_${kind} test_tube_stream.c)
  target_compile_options(test_tube_stream_${kind} PRIVATE -Wall -Wextra -Wpedantic -Werror)
  target_link_libraries(test_tube_stream_${kind} PRIVATE jerkplan::${kind} m)
  add_test(NAME test_tube_stream_${kind} COMMAND test_tube_stream_${kind})
endforeach()

# The memcheck run's negative control (not a ctest: it passes on its own;
# run_c_tests.sh expects valgrind to fail it). -Wno-maybe-uninitialized:
# its uninitialised read is the point.
add_executable(memcheck_canary memcheck_canary.c)
target_compile_options(memcheck_canary PRIVATE -Wall -Wextra -Wpedantic -Werror -Wno-maybe-uninitialized)
target_link_libraries(memcheck_canary PRIVATE jerkplan::static)
