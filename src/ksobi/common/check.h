#pragma once
/// Always-on checks for programming errors (not for bad input: see error.h).

#include <cstdio>
#include <cstdlib>

#define KSOBI_CHECK(cond)                                                           \
  do {                                                                              \
    if (!(cond)) {                                                                  \
      std::fprintf(stderr, "%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond); \
      std::abort();                                                                 \
    }                                                                               \
  } while (0)
