/* Local shading for the whitted integrator: the lecture's Phong model (eq. 11), and every other
 * non-specular material through its scattering model (kernels/bsdf.cl), per wavelength lane. Each
 * material kind is compiled in only when the scene uses it. */
#ifndef SPECTRACE_SHADING_CL
#define SPECTRACE_SHADING_CL

#include "geometry.cl"
#include "bsdf.cl"
#include "lights.cl"

/* The light a point light of radiant intensity I (W sr^-1 nm^-1) delivers at distance d is I / d^2
 * (irradiance at normal incidence): the Ii(lambda) of eq. 11. */

#define ST_RAY_WIDTH 1
#include "width/define.cl"
#include "width/shading.cl"
#include "width/undef.cl"

#ifdef ST_WIDTH_16
#define ST_RAY_WIDTH 16
#include "width/define.cl"
#include "width/shading.cl"
#include "width/undef.cl"
#endif

#endif
