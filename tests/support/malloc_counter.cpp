#include "malloc_counter.hpp"

#include <atomic>
#include <cstddef>

namespace {
std::atomic<long> g_count{0};
std::atomic<bool> g_active{false};
}  // namespace

// Not under the sanitizers: they interpose malloc themselves (HAMR_SANITIZE is
// set by tests/support/CMakeLists.txt when the build is instrumented).
#if defined(__GLIBC__) && !defined(HAMR_SANITIZE)
namespace {
void note_allocation() {
  if (g_active.load(std::memory_order_relaxed)) g_count.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  note_allocation();
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  note_allocation();
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  note_allocation();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  note_allocation();
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  note_allocation();
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  note_allocation();
  *p = __libc_memalign(a, n);
  return *p || n == 0 ? 0 : 12;  // ENOMEM
}
}
namespace hamr::test {
bool malloc_counting_supported() { return true; }
}  // namespace hamr::test
#else
namespace hamr::test {
bool malloc_counting_supported() { return false; }
}  // namespace hamr::test
#endif

namespace hamr::test {
MallocCounter::MallocCounter() {
  g_count.store(0, std::memory_order_relaxed);
  g_active.store(true, std::memory_order_relaxed);
}
MallocCounter::~MallocCounter() { g_active.store(false, std::memory_order_relaxed); }
long MallocCounter::count() const { return g_count.load(std::memory_order_relaxed); }
}  // namespace hamr::test
