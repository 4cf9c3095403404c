#include "malloc_counter.hpp"

#include <cstddef>

namespace {
long g_count = 0;
bool g_active = false;
}  // namespace

#if defined(__GLIBC__) && !defined(__SANITIZE_ADDRESS__)
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);

void* malloc(std::size_t n) {
  if (g_active) ++g_count;
  return __libc_malloc(n);
}
void* calloc(std::size_t k, std::size_t n) {
  if (g_active) ++g_count;
  return __libc_calloc(k, n);
}
void* realloc(void* p, std::size_t n) {
  if (g_active) ++g_count;
  return __libc_realloc(p, n);
}
void* memalign(std::size_t a, std::size_t n) {
  if (g_active) ++g_count;
  return __libc_memalign(a, n);
}
void* aligned_alloc(std::size_t a, std::size_t n) {
  if (g_active) ++g_count;
  return __libc_memalign(a, n);
}
int posix_memalign(void** p, std::size_t a, std::size_t n) {
  if (g_active) ++g_count;
  *p = __libc_memalign(a, n);
  return *p || n == 0 ? 0 : 12;  // ENOMEM
}
}
namespace hamr::sim::test {
bool malloc_counting_supported() { return true; }
}  // namespace hamr::sim::test
#else
namespace hamr::sim::test {
bool malloc_counting_supported() { return false; }
}  // namespace hamr::sim::test
#endif

namespace hamr::sim::test {
MallocCounter::MallocCounter() {
  g_count = 0;
  g_active = true;
}
MallocCounter::~MallocCounter() { g_active = false; }
long MallocCounter::count() const { return g_count; }
}  // namespace hamr::sim::test
