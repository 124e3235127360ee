#pragma once
// Storage that no other data shares a page with. The blocks of one batch run
// on different threads and write their scratch at every step; two threads
// working within one 4-KB page slow each other down even on different cache
// lines (the prefetchers work within a page). Measured, two blocks of a
// batch on 2 threads, each against its time alone: 128, 256 and 1,024 bytes
// apart 1.2-1.45x slower, 4,096 bytes apart 1.03x (docs/performance.md).
#include <cstddef>
#include <new>
#include <vector>

namespace engine {

// A page.
inline constexpr std::size_t kApartBytes = 4096;

// Allocations on kApartBytes boundaries, in whole multiples of it.
template <class T>
struct ApartAllocator {
  using value_type = T;
  static constexpr std::align_val_t kAlign{kApartBytes};
  ApartAllocator() = default;
  template <class U>
  ApartAllocator(const ApartAllocator<U>&) {}
  static std::size_t bytes(std::size_t n) { return (n * sizeof(T) + kApartBytes - 1) / kApartBytes * kApartBytes; }
  T* allocate(std::size_t n) { return static_cast<T*>(::operator new(bytes(n), kAlign)); }
  void deallocate(T* p, std::size_t) { ::operator delete(p, kAlign); }
  friend bool operator==(const ApartAllocator&, const ApartAllocator&) { return true; }
};

template <class T>
using ApartVector = std::vector<T, ApartAllocator<T>>;

}  // namespace engine
