// Counting heap allocations, for the tests that check that something allocates nothing. Include
// it FIRST, in one translation unit of a test executable of its own: it defines
// EIGEN_RUNTIME_NO_MALLOC and eigen_assert before any Eigen header, and replaces the global
// operator new and delete.
//
// Every heap allocation is counted twice over. Eigen's own allocations go through its
// EIGEN_RUNTIME_NO_MALLOC hook, whose eigen_assert is redefined here to count (the default is a
// plain assert, compiled out under NDEBUG, so it could never fail in a release build);
// everything else (std::vector, std::string, …) goes through the replaced global operator new.
#pragma once

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

namespace ftk_test {
inline std::atomic<long> eigen_assert_failures{0};
inline std::atomic<long> new_calls{0};
inline std::atomic<bool> counting{false};
inline void eigen_assert_failed(const char* expr, const char* file, int line) {
  ++eigen_assert_failures;
  std::fprintf(stderr, "%s:%d: eigen_assert(%s) failed\n", file, line, expr);
}
}  // namespace ftk_test

#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x) \
  ((x) ? static_cast<void>(0) : ::ftk_test::eigen_assert_failed(#x, __FILE__, __LINE__))

#include <Eigen/Core>

// ---- counting global operator new ------------------------------------------------------------

namespace ftk_test {
void* counted_alloc(std::size_t size) {
  if (counting) ++new_calls;
  if (void* p = std::malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* counted_aligned_alloc(std::size_t size, std::align_val_t al) {
  if (counting) ++new_calls;
  const std::size_t a = static_cast<std::size_t>(al);
  if (void* p = std::aligned_alloc(a, (size + a - 1) / a * a)) return p;
  throw std::bad_alloc();
}
}  // namespace ftk_test

void* operator new(std::size_t size) { return ftk_test::counted_alloc(size); }
void* operator new[](std::size_t size) { return ftk_test::counted_alloc(size); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ftk_test::counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return ftk_test::counted_alloc(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t al) {
  return ftk_test::counted_aligned_alloc(size, al);
}
void* operator new[](std::size_t size, std::align_val_t al) {
  return ftk_test::counted_aligned_alloc(size, al);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }

namespace ftk_test {

/// Counts heap allocations between construction and stop(); no gtest macro may run inside.
/// (The counters are named in full: new_calls() here is the count of one watch.)
class AllocationWatch {
 public:
  AllocationWatch() {
    eigen0_ = ftk_test::eigen_assert_failures;
    new0_ = ftk_test::new_calls;
    ftk_test::counting = true;
    Eigen::internal::set_is_malloc_allowed(false);
  }
  ~AllocationWatch() { stop(); }
  void stop() {
    if (stopped_) return;
    Eigen::internal::set_is_malloc_allowed(true);
    ftk_test::counting = false;
    eigen_ = ftk_test::eigen_assert_failures - eigen0_;
    new_ = ftk_test::new_calls - new0_;
    stopped_ = true;
  }
  long eigen_allocations() const { return eigen_; }
  long new_calls() const { return new_; }

 private:
  long eigen0_ = 0, new0_ = 0, eigen_ = 0, new_ = 0;
  bool stopped_ = false;
};

}  // namespace ftk_test
