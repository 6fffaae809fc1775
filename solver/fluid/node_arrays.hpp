#pragma once
// One allocation for all per-node arrays of the lattice, structure of arrays.
// The arrays start an odd number of cache lines apart modulo the page size:
// lattice sizes are often powers of two, and the ~30 streams one sweep walks
// would otherwise all map to the same cache sets. The memory is left untouched
// here so the first sweep places each page on the thread that will use it.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <new>
#ifdef __linux__
#include <sys/mman.h>
#endif

namespace cytosol {

template <class T>
class NodeArrays {
 public:
  NodeArrays(int arrays, std::int64_t nodes) : stride_(stride_for(nodes)) {
    const std::size_t bytes = round_up(sizeof(T) * stride_ * arrays, huge_page);
    void* p = std::aligned_alloc(huge_page, bytes);
    if (p == nullptr) throw std::bad_alloc();
#ifdef __linux__
    madvise(p, bytes, MADV_HUGEPAGE);  // fewer TLB misses over ~30 streams; advisory
#endif
    data_.reset(static_cast<T*>(p));
  }
  T* operator[](int array) { return data_.get() + array * stride_; }
  const T* operator[](int array) const { return data_.get() + array * stride_; }

 private:
  static constexpr std::size_t line = 64, page = 4096, huge_page = std::size_t{2} << 20;
  static std::size_t round_up(std::size_t v, std::size_t to) { return (v + to - 1) / to * to; }
  static std::int64_t stride_for(std::int64_t nodes) {
    const std::size_t bytes = round_up(sizeof(T) * nodes, page) + line;
    return static_cast<std::int64_t>(bytes / sizeof(T));
  }
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::int64_t stride_;
  std::unique_ptr<T[], Free> data_;
};

}  // namespace cytosol
