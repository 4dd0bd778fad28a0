// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// The command line's own stderr. The libraries it calls (libnifti, libpng, CImg, TBB) print to
// file descriptor 2 in ways that cannot all be turned off, and the README promises one line per
// error; so main() points descriptor 2 at /dev/null for the run and keeps the real stderr for the
// error line and the --verbose progress, which go through diagnostics().

#ifndef AG_CLI_DIAGNOSTICS_H
#define AG_CLI_DIAGNOSTICS_H

#include <ostream>

namespace ag_cli {

/// The stream of the error line and of progress lines: the real stderr, even while descriptor 2
/// is silenced.
std::ostream& diagnostics();

/// Points descriptor 2 at /dev/null and diagnostics() at a copy of the former descriptor 2,
/// unless the environment variable AG_CLI_LIBRARY_STDERR is set (for debugging, sanitizer runs).
void silence_library_stderr();

} // namespace ag_cli

#endif // AG_CLI_DIAGNOSTICS_H
