/* Visibility between two points, for every shadow ray and camera connection: a segment from a
 * surface point (its origin offset off the surface, kernels/width/surface.cl) to a target, and what
 * crosses it: nothing behind anything opaque, the specular transmittance of every thin sheet it
 * passes straight through, and the light that polarisers on the way pass. */
#ifndef SPECTRACE_VISIBILITY_CL
#define SPECTRACE_VISIBILITY_CL

#include "geometry.cl"
#include "polarisation.cl" /* polarisers on the way; empty without ST_HAS_POLARISATION */

#define ST_MAX_SHEETS 8u

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/visibility.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/visibility.cl"
#include "width/undef.cl"
#endif

#endif
