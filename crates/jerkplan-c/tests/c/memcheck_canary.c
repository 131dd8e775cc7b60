/*
 * The negative control of the memcheck run (run_c_tests.sh with
 * JERKPLAN_MEMCHECK=1): a program with two deliberate defects, so that a
 * memcheck that silently checks nothing (a changed flag, a valgrind that
 * does not follow the program) fails the run instead of passing it.
 *
 *   1. a segment planned and never freed: one definite leak of the
 *      handle's allocation (the library's own storage, so this also shows
 *      that valgrind sees allocations made inside libjerkplan);
 *   2. a branch on an uninitialised double: one "conditional jump depends
 *      on uninitialised value" error.
 *
 * The program itself succeeds (exit 0); only valgrind may fail it.
 */
#include <stdio.h>
#include <stdlib.h>

#include "jerkplan.h"

int main(void) {
  jp_limits lim = {444.5, 2540.0, 79760.0};
  jp_segment *seg = NULL;
  if (jp_segment_plan(0.0, 300.0, 0.0, 0.0, 0.0, lim, JP_SHAPE_SINE, &seg, NULL, 0) != JP_OK) {
    return 1;
  }
  seg = NULL; /* defect 1: the handle is lost, never freed */
  double *x = malloc(sizeof *x);
  if (x == NULL) {
    return 1;
  }
  /* defect 2: *x was never written */
  if (*x > 0.0) {
    puts("positive");
  } else {
    puts("not positive");
  }
  free(x);
  return 0;
}
