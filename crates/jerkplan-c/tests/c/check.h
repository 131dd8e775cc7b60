/*
 * The C tests' shared check (included by every test_*.c): CHECK(cond)
 * counts a pass, or counts a failure and reports the line, the condition
 * and the last error message written into `msg` (each test passes
 * `msg, sizeof msg` to the calls that take one). Each test prints
 * "N passed, N failed" last and exits non-zero on any failure.
 */
#ifndef JERKPLAN_C_TESTS_CHECK_H
#define JERKPLAN_C_TESTS_CHECK_H

#include <stdio.h>

static int passed = 0;
static int failed = 0;
static char msg[256];

#define CHECK(cond)                                                       \
  do {                                                                    \
    if (cond) {                                                           \
      ++passed;                                                           \
    } else {                                                              \
      ++failed;                                                           \
      fprintf(stderr, "%s:%d: CHECK failed: %s (msg: %s)\n", __FILE__,    \
              __LINE__, #cond, msg);                                      \
    }                                                                     \
  } while (0)

#endif
