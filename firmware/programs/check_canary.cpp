// SPDX-License-Identifier: MIT
// Deliberately breaks every rule the binary checks enforce, so that tests can show each
// check fails on it (the <target>.check.catches_* tests, WILL_FAIL): a heap allocation, a
// float multiply (a soft-float helper call on M0+/M3, a VFP instruction on M4F/M7).
// Compiled into a static library that nothing links.
#include <cstdlib>

void* canary_allocates(unsigned n) {
  return std::malloc(n);
}
float canary_multiplies(float a, float b) {
  return a * b;
}
