/* Per-kind views of a packed material: which StMaterial field holds what for each kind is written
 * once here (and in the packer, host/render/packed_scene.cpp, with the table in
 * kernels/shared/layout.h); kernel code asks by name. Rows are spectrum-table rows
 * (ST_NO_SPECTRUM: none). */
#ifndef SPECTRACE_MATERIALS_CL
#define SPECTRACE_MATERIALS_CL

#include "shared/layout.h"

typedef __global const StMaterial* MaterialRef;

/* Lambert, mirror, glossy, retroreflective, thin sheet: the (diffuse) reflectance; checker: the
 * even cells'. */
inline uint reflectance_row(MaterialRef m) { return m->spectrum_a; }

/* The lecture's Phong model (eq. 11). */
inline uint phong_ambient_row(MaterialRef m) { return m->spectrum_a; }
inline uint phong_diffuse_row(MaterialRef m) { return m->spectrum_b; }
inline float phong_ks(MaterialRef m) { return m->ks; }
inline float phong_exponent(MaterialRef m) { return m->exponent; }

/* A Lambert surface's own emitted radiance. */
inline uint lambert_emission_row(MaterialRef m) { return m->spectrum_b; }
inline bool lambert_emits(MaterialRef m) { return m->kind == ST_MATERIAL_LAMBERT && m->spectrum_b != ST_NO_SPECTRUM; }

/* Glossy and retroreflective: the lobe's weight and exponent. */
inline float lobe_weight(MaterialRef m) { return m->ks; }
inline float lobe_exponent(MaterialRef m) { return m->exponent; }

/* A thin sheet: diffuse and specular transmittance (the latter only for mixed transmission). */
inline uint sheet_diffuse_transmittance_row(MaterialRef m) { return m->spectrum_b; }
inline uint sheet_specular_transmittance_row(MaterialRef m) { return m->spectrum_c; }
inline bool has_specular_transmission(MaterialRef m) {
    return m->kind == ST_MATERIAL_THIN_SHEET && m->spectrum_c != ST_NO_SPECTRUM;
}

/* A linear polariser: its transmittances along and across its axis, and the axis (world). */
inline bool is_polariser(MaterialRef m) { return m->kind == ST_MATERIAL_POLARISER; }
inline uint polariser_transmittance_row(MaterialRef m) { return m->spectrum_a; }
inline uint polariser_blocked_row(MaterialRef m) { return m->spectrum_b; }
inline float3 polariser_axis(MaterialRef m) { return (float3)(m->ks, m->exponent, m->param_c); }

/* Emissive: the radiance and the emission cone about the normal (cosines; outer < -1: none). */
inline uint emissive_radiance_row(MaterialRef m) { return m->spectrum_a; }
inline float emissive_cone_outer(MaterialRef m) { return m->ks; }
inline float emissive_cone_inner(MaterialRef m) { return m->exponent; }

/* Checker: the odd cells' reflectance and 1 / cell size. */
inline uint checker_odd_row(MaterialRef m) { return m->spectrum_b; }
inline float checker_inv_size(MaterialRef m) { return m->ks; }

/* A conductor (a mirror flagged ST_MATERIAL_CONDUCTOR): its complex index eta + i k relative to
 * air, and the index of the medium outside it. */
inline bool is_conductor(MaterialRef m) { return (m->flags & ST_MATERIAL_CONDUCTOR) != 0u; }
inline uint conductor_eta_row(MaterialRef m) { return m->spectrum_b; }
inline uint conductor_k_row(MaterialRef m) { return m->spectrum_c; }
inline uint conductor_index_outside_row(MaterialRef m) { return m->spectrum_d; }

/* A thin film on a dielectric or a conductor: its index, 2 pi / wavelength, and its thickness (nm)
 * at world height y, linear between two (y, nm) points and held beyond them. */
inline bool has_coating(MaterialRef m) { return m->spectrum_e != ST_NO_SPECTRUM; }
inline uint coating_index_row(MaterialRef m) { return m->spectrum_e; }
inline uint coating_wavenumber_row(MaterialRef m) { return m->spectrum_f; }
inline float coating_y0(MaterialRef m) { return m->ks; }
inline float coating_nm0(MaterialRef m) { return m->exponent; }
inline float coating_y1(MaterialRef m) { return m->param_c; }
inline float coating_nm1(MaterialRef m) { return m->param_d; }

/* Dielectric: the media on either side, relative to air, and their attenuation per scene unit. */
inline uint dielectric_index_inside_row(MaterialRef m) { return m->spectrum_a; }
inline uint dielectric_index_outside_row(MaterialRef m) { return m->spectrum_b; }
inline uint dielectric_attenuation_inside_row(MaterialRef m) { return m->spectrum_c; }
inline uint dielectric_attenuation_outside_row(MaterialRef m) { return m->spectrum_d; }

#endif
