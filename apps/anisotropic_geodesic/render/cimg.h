// Copyright (c) 2026 The Anisotropic_geodesic developers.
// SPDX-License-Identifier: LGPL-3.0-or-later OR LicenseRef-Commercial
//
// Author(s): The Anisotropic_geodesic developers

// CImg without a display, in the files that draw or write pictures only: it is a large header,
// and a build without CImg (AG_HAVE_CIMG undefined) still has every other output.

#ifndef AG_CLI_RENDER_CIMG_H
#define AG_CLI_RENDER_CIMG_H

#ifdef AG_HAVE_CIMG
#ifndef cimg_display
#define cimg_display 0
#endif
#include <CImg.h>
#endif

#endif // AG_CLI_RENDER_CIMG_H
