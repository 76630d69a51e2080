// Counts every heap allocation of the test program that links
// catchopt::test_allocation_counter (tests/support/src/allocation_counter.cpp).
// Eigen allocates through std::malloc (not operator new), so malloc itself is
// counted: replaced (forwarding to glibc's __libc_malloc, realloc and calloc
// likewise) or, under AddressSanitizer, whose malloc must stay in place,
// observed through the sanitizer's allocation hooks. The replacement is
// defined once, in that source, which is an object library so the linker
// keeps it: link it into a program of its own (the whole program's allocator
// is replaced), never into a test binary that does not count.
#pragma once

namespace catchopt::test {

/// Heap allocations (malloc, realloc, calloc, and operator new through them)
/// since the program started; read before and after the code under test.
long allocationCount();

}  // namespace catchopt::test
