#pragma once
// Storage that no other data shares a cache line with. Two threads writing
// (or one writing, one reading) within kApartBytes of each other slow each
// other down (false sharing): the blocks of one batch run on different
// threads, and their scratch is written at every step.
#include <cstddef>
#include <new>
#include <vector>

namespace engine {

// A cache line and the one the hardware prefetches beside it.
inline constexpr std::size_t kApartBytes = 128;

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
