// Global operator new/delete replacements that count heap allocations, for
// proving that a real-time step does not allocate (pinocchio's
// CHECK_RUNTIME_MALLOC idea, at the level of the whole program). Include in
// exactly one translation unit of a binary (a test or a bench), never in a
// library.
#pragma once

#include <atomic>
#include <cstdlib>
#include <new>

namespace impedance_transfer::alloc_counter {
inline std::atomic<long>& count() {
  static std::atomic<long> c{0};
  return c;
}
inline long allocations() { return count().load(std::memory_order_relaxed); }
}  // namespace impedance_transfer::alloc_counter

void* operator new(std::size_t n) {
  impedance_transfer::alloc_counter::count().fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) {
  impedance_transfer::alloc_counter::count().fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  impedance_transfer::alloc_counter::count().fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  impedance_transfer::alloc_counter::count().fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
