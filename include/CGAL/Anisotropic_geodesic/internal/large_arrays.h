// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_LARGE_ARRAYS_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_LARGE_ARRAYS_H

#include <CGAL/assertions.h>

#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// The solver's per-node arrays are large (tens of MB on a 1000^2 grid or a 200^3 band) and are
// written once, right after they are allocated: the first touch of each 4 KiB page is a page
// fault, which dominated the preparation on the virtual machines we measured (48 MB: 150 ms in
// 4 KiB pages, 11 ms in 2 MiB pages). On Linux, where transparent huge pages are often given
// only on request ("madvise" mode), the arrays of 2 MiB or more ask for them. It is a hint:
// values are unchanged, and where the system refuses it (or elsewhere than on Linux) nothing
// happens.
inline void advise_huge_pages(const void* p, std::size_t bytes)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if(p == nullptr || bytes < (std::size_t(2) << 20)) return;
  const std::uintptr_t page = 4096;  // madvise needs a page-aligned start; the range is rounded inwards
  const std::uintptr_t a = (reinterpret_cast<std::uintptr_t>(p) + page - 1) & ~(page - 1);
  const std::uintptr_t e = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(page - 1);
  if(e > a) (void)madvise(reinterpret_cast<void*>(a), e - a, MADV_HUGEPAGE);
#else
  (void)p;
  (void)bytes;
#endif
}

// v = n copies of `value`, in fresh storage that asks for huge pages before it is first written.
template <class T, class A>
void assign_large(std::vector<T, A>& v, std::size_t n, const T& value)
{
  if(v.capacity() < n) {
    std::vector<T, A>().swap(v);
    v.reserve(n);
    advise_huge_pages(v.data(), n * sizeof(T));
  }
  v.assign(n, value);
}

// The empty v resized to n default-constructed elements, likewise (for types whose default
// constructor leaves them uninitialised, the pages are then first written by whoever fills them).
template <class T, class A>
void resize_large(std::vector<T, A>& v, std::size_t n)
{
  CGAL_precondition(v.empty());
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.resize(n);
}

// v = the elements of [first, last) (a forward range of n elements), in fresh storage that asks
// for huge pages before it is first written.
template <class T, class A, class Iterator>
void assign_large(std::vector<T, A>& v, Iterator first, Iterator last, std::size_t n)
{
  std::vector<T, A>().swap(v);
  v.reserve(n);
  advise_huge_pages(v.data(), n * sizeof(T));
  v.assign(first, last);
}

// A copy of `src` in storage that asks for huge pages.
template <class T, class A>
std::vector<T, A> copy_large(const std::vector<T, A>& src)
{
  std::vector<T, A> v;
  assign_large(v, src.begin(), src.end(), src.size());
  return v;
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_LARGE_ARRAYS_H
