// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

#ifndef CGAL_ANISOTROPIC_GEODESIC_RESOURCE_LIMITS_H
#define CGAL_ANISOTROPIC_GEODESIC_RESOURCE_LIMITS_H

// The process-wide memory and work limits that the entry points check their estimates against
// before allocating (grids, bands, volume images, kernels) or looping (assignments, refinements).

#include <CGAL/Anisotropic_geodesic/Errors.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <unistd.h>
#endif

namespace CGAL {
namespace Anisotropic_geodesic {

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief The physical memory of the machine in bytes (`sysconf(_SC_PHYS_PAGES) * _SC_PAGE_SIZE`),
or 0 where it is unknown.
*/
inline std::uint64_t physical_memory()
{
#if defined(_SC_PHYS_PAGES) && defined(_SC_PAGE_SIZE)
  const long pages = sysconf(_SC_PHYS_PAGES), page = sysconf(_SC_PAGE_SIZE);
  if(pages > 0 && page > 0) return std::uint64_t(pages) * std::uint64_t(page);
#endif
  return 0;
}

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief The default memory limit: half the physical memory (`physical_memory() / 2`), or 4 GiB
where the physical memory is unknown. Half, so that one run leaves the machine usable and an
estimate that is off by a small factor still fails before the system does.
*/
inline std::uint64_t default_memory_limit()
{
  const std::uint64_t m = physical_memory();
  return m > 0 ? m / 2 : (std::uint64_t(4) << 30);
}

/// \cond SKIP_IN_MANUAL
namespace internal {
inline std::atomic<std::uint64_t>& memory_limit_storage()
{
  static std::atomic<std::uint64_t> limit{0};  // 0: the default
  return limit;
}
inline std::atomic<double>& work_limit_storage()
{
  static std::atomic<double> limit{0};  // 0: the default
  return limit;
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief The memory limit in bytes that the package's estimates are checked against
(`default_memory_limit()` unless `set_memory_limit()` changed it).
*/
inline std::uint64_t memory_limit()
{
  const std::uint64_t m = internal::memory_limit_storage().load();
  return m > 0 ? m : default_memory_limit();
}

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief Sets the memory limit for the whole process (0 restores the default). The estimates
count the package's own arrays of the largest allocation about to be made, not the memory already
in use, so the limit bounds what one call may add.
*/
inline void set_memory_limit(std::uint64_t bytes) { internal::memory_limit_storage().store(bytes); }

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief The work limit: the number of elementary steps (node visits, kernel taps, assignment
steps) that one call may plan; `1e12` by default (hours on one core) unless `set_work_limit()`
changed it.
*/
inline double work_limit()
{
  const double w = internal::work_limit_storage().load();
  return w > 0 ? w : 1e12;
}

/*!
\ingroup PkgAnisotropicGeodesicRef

\brief Sets the work limit for the whole process (0 restores the default).
*/
inline void set_work_limit(double steps) { internal::work_limit_storage().store(steps > 0 ? steps : 0); }

/// \cond SKIP_IN_MANUAL
namespace internal {

inline std::string bytes_text(double b)
{
  std::ostringstream s;
  s.precision(3);
  if(!(b < 1e30)) s << b << " bytes";
  else if(b >= double(std::uint64_t(1) << 30)) s << b / double(std::uint64_t(1) << 30) << " GiB";
  else if(b >= double(1 << 20)) s << b / double(1 << 20) << " MiB";
  else s << b << " bytes";
  return s.str();
}

// Throws Resource_limit before `what` allocates about `bytes` (a double: no product overflows it)
// when that exceeds memory_limit().
inline void check_memory_estimate(const std::string& what, double bytes)
{
  const double limit = double(memory_limit());
  if(!(bytes <= limit))
    throw Resource_limit(what + " needs about " + bytes_text(bytes) + ", more than the memory limit of " +
                         bytes_text(limit));
}

// Throws Resource_limit before `what` starts about `steps` elementary steps when that exceeds work_limit().
inline void check_work_estimate(const std::string& what, double steps)
{
  const double limit = work_limit();
  if(!(steps <= limit)) {
    std::ostringstream s;
    s.precision(3);
    s << what << " needs about " << steps << " steps, more than the work limit of " << limit;
    throw Resource_limit(s.str());
  }
}

} // namespace internal
/// \endcond

} // namespace Anisotropic_geodesic
} // namespace CGAL

#endif // CGAL_ANISOTROPIC_GEODESIC_RESOURCE_LIMITS_H
