// The assertion of the C++ unit tests: CHECK(cond, printf-format, ...) counts
// the check, and on failure prints file:line and the message and counts the
// failure; report() prints the tally and gives main's exit status.
#pragma once

#include <cstdio>

namespace impedance_transfer_test {
inline int failures = 0, checks = 0;

inline int report() {
  std::printf("%d checks, %d failed\n", checks, failures);
  return failures == 0 ? 0 : 1;
}
}  // namespace impedance_transfer_test

#define CHECK(cond, ...)                               \
  do {                                                 \
    ++impedance_transfer_test::checks;                 \
    if (!(cond)) {                                     \
      ++impedance_transfer_test::failures;             \
      std::printf("FAIL %s:%d: ", __FILE__, __LINE__); \
      std::printf(__VA_ARGS__);                        \
      std::printf("\n");                               \
    }                                                  \
  } while (0)
