#pragma once
// Memory for arrays of many megabytes that go to Python. Filling fresh memory costs a page
// fault per 4 KiB page, which for a stream read into numpy costs more than the parsing; Debian's
// kernels give transparent huge pages only where asked (madvise), so buffers of 4 MiB and more
// are mapped on 2 MiB boundaries and advised, and fault once per 2 MiB.
#include <sys/mman.h>

#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

namespace fapkit::python {

template <class T>
struct LargeAllocator {
  using value_type = T;
  static constexpr std::size_t huge_page = std::size_t{2} << 20;
  static constexpr std::size_t threshold = std::size_t{4} << 20;

  LargeAllocator() = default;
  template <class U>
  LargeAllocator(const LargeAllocator<U>&) {}

  T* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < threshold) return static_cast<T*>(::operator new(bytes));
    // Map a huge page more than needed, then give back the ends outside the aligned span.
    const std::size_t mapped = bytes + huge_page;
    void* start = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (start == MAP_FAILED) throw std::bad_alloc();
    const auto begin = reinterpret_cast<std::uintptr_t>(start);
    const std::uintptr_t aligned = (begin + huge_page - 1) & ~(huge_page - 1);
    const std::size_t head = aligned - begin, tail = mapped - head - rounded(bytes);
    if (head > 0) munmap(start, head);
    if (tail > 0) munmap(reinterpret_cast<void*>(aligned + rounded(bytes)), tail);
#ifdef MADV_HUGEPAGE
    madvise(reinterpret_cast<void*>(aligned), rounded(bytes), MADV_HUGEPAGE);  // advice: failure is harmless
#endif
    return reinterpret_cast<T*>(aligned);
  }

  void deallocate(T* pointer, std::size_t n) noexcept {
    const std::size_t bytes = n * sizeof(T);
    if (bytes < threshold) return ::operator delete(pointer);
    munmap(pointer, rounded(bytes));
  }

  // Elements made without a value are left unwritten (the fresh pages are zero anyway, and
  // every user here fills what it sizes): resize() does not write the buffer twice.
  template <class U>
  void construct(U* at) noexcept {
    ::new (static_cast<void*>(at)) U;
  }
  template <class U, class... Arguments>
  void construct(U* at, Arguments&&... arguments) {
    ::new (static_cast<void*>(at)) U(std::forward<Arguments>(arguments)...);
  }

  friend bool operator==(const LargeAllocator&, const LargeAllocator&) { return true; }

 private:
  // Whole 4 KiB pages, as mmap counts them.
  static std::size_t rounded(std::size_t bytes) { return (bytes + 4095) & ~std::size_t{4095}; }
};

template <class T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

}  // namespace fapkit::python
