#pragma once
// Heap-allocation counter for tests of the "no heap allocation in per-step
// hot paths" rule.
//
// malloc_counter.cpp interposes the C allocation functions of this test
// executable (malloc, calloc, realloc, memalign, aligned_alloc,
// posix_memalign) and forwards them to glibc's __libc_* implementations.
// Every C++ allocation is counted too: libstdc++'s global operator new (all
// its variants: sized, array, aligned, nothrow) obtains its memory from
// malloc / aligned_alloc, so there is deliberately no operator new
// replacement here. Eigen's heap storage (handmade_aligned_malloc or
// aligned_alloc) is counted the same way. Frees are not counted.
//
// Counting needs glibc and is switched off under AddressSanitizer (which
// owns malloc); malloc_counting_supported() then returns false and tests
// should GTEST_SKIP(). Link the target hamr_test_support into test
// executables only.

namespace hamr::test {

/// True iff allocations are actually counted in this build (glibc, no ASan).
bool malloc_counting_supported();

/// Counts allocation calls made (by any thread) while it is alive. The count
/// starts at zero on construction; counters must not be nested.
class MallocCounter {
 public:
  MallocCounter();
  ~MallocCounter();
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;
  /// Number of allocation calls since construction.
  long count() const;
};

}  // namespace hamr::test
