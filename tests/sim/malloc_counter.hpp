#pragma once
// Counts heap allocations (malloc, and operator new through it) made while a
// MallocCounter is alive. glibc only: malloc is interposed in
// malloc_counter.cpp and forwards to __libc_malloc.

namespace hamr::sim::test {

bool malloc_counting_supported();

class MallocCounter {
 public:
  MallocCounter();
  ~MallocCounter();
  MallocCounter(const MallocCounter&) = delete;
  MallocCounter& operator=(const MallocCounter&) = delete;
  long count() const;
};

}  // namespace hamr::sim::test
