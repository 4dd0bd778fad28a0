// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_INTERNAL_PARALLEL_FOR_H
#define CGAL_ANISOTROPIC_GEODESIC_INTERNAL_PARALLEL_FOR_H

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <type_traits>

namespace CGAL {
namespace Anisotropic_geodesic {
namespace internal {

// Whether `ConcurrencyTag` asks for threads and TBB is linked: `CGAL::Parallel_tag` and
// `CGAL::Parallel_if_available_tag` with TBB; `CGAL::Sequential_tag`, or no TBB, run serially.
template <class ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value;
#else
  return false;
#endif
}

// The one parallel loop of the package: calls f(i) for every i < n, on TBB threads when
// `ConcurrencyTag` asks for them (see `runs_in_parallel()`), in index order otherwise. The calls
// must be independent. Deterministic exceptions: when calls throw, the exception rethrown is that
// of the smallest index that throws, as in the serial loop (indices above a failure are skipped,
// those below still run), so an error message names the same item whatever the threads.
template <class ConcurrencyTag, class F>
void parallel_for(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(runs_in_parallel<ConcurrencyTag>()) {
    std::mutex mutex;
    std::exception_ptr error;
    std::atomic<std::size_t> failed(n);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) {
        if(i > failed.load(std::memory_order_relaxed)) return;
        try {
          f(i);
        } catch(...) {
          std::lock_guard<std::mutex> lock(mutex);
          if(i < failed.load()) {
            failed.store(i);
            error = std::current_exception();
          }
          return;
        }
      }
    });
    if(error) std::rethrow_exception(error);
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

} // namespace internal
} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_INTERNAL_PARALLEL_FOR_H
