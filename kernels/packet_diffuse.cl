/* Plain diffuse surfaces (Lambert, checker) across a packet's lanes: where a dispersed packet
 * lands on a screen, a floor or a wall, its lanes' shadow rays, camera connections and sampled
 * bounces run together instead of one lane at a time. Each function is the scalar one of
 * bsdf.cl, lights.cl, visibility.cl or light.cl written across lanes (named beside it), for the
 * material kinds whose scattering is rho / pi alone; every other kind runs the scalar code per
 * lane (kernels/packet.cl). */
#ifndef SPECTRACE_PACKET_DIFFUSE_CL
#define SPECTRACE_PACKET_DIFFUSE_CL

#include "transport.cl"
#include "lights.cl"

#ifdef ST_PACKETS

/* cone_factor (common.cl) across lanes. */
inline lanes_t cone_factor_lanes(lanes_t c, real cos_outer, real cos_inner) {
    if (cos_outer < REAL(-1.0)) return (lanes_t)(1);
    const lanes_t x = (c - cos_outer) / (cos_inner - cos_outer);
    const lanes_t smooth = select(x * x * (REAL(3.0) - REAL(2.0) * x), (lanes_t)(0), c <= cos_outer);
    return select(smooth, (lanes_t)(1), c >= cos_inner);
}

/* An emitter's radiance towards each lane's viewer, times its emission cone (emission_cone,
 * lights.cl), for the lanes in `in`. */
inline lanes_t packet_emitted(const SceneRefs* sc, const Packet* p, const Surface_x16* ps, MaterialRef mat, uint group,
                              lmask_t in) {
    const lanes_t le = spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(mat), group);
    const lanes_t cone = cone_factor_lanes(-dot3(p->ray.direction, ps->nf), (real)emissive_cone_outer(mat), (real)emissive_cone_inner(mat));
    return select((lanes_t)(0), p->weight * le * cone, in);
}

/* A material whose scattering is rho / pi on the arriving side and nothing else. */
inline bool plain_diffuse(MaterialRef m) { return m->kind == ST_MATERIAL_LAMBERT || m->kind == ST_MATERIAL_CHECKER; }

/* arrives_above (bsdf.cl) per lane: the lanes whose ray arrives from above the shading normal. */
inline lmask_t packet_arrives_above(const Packet* p, const Surface_x16* ps) { return ~(dot3(p->ray.direction, ps->n) > 0); }

/* rho per lane (material_scatter, bsdf.cl: a checker's cell parity per lane's point). */
inline lanes_t packet_diffuse_reflectance(const SceneRefs* sc, MaterialRef mat, const Surface_x16* ps, uint group) {
    const lanes_t rho = spectrum_lanes(sc->spectra, sc->lanes, reflectance_row(mat), group);
#ifdef ST_HAS_CHECKER
    if (mat->kind == ST_MATERIAL_CHECKER) {
        const real inv = (real)checker_inv_size(mat);
        const lint_t q = convert_int16(floor(ps->p.x * inv + REAL(0.5) * ps->nf.x)) +
                         convert_int16(floor(ps->p.y * inv + REAL(0.5) * ps->nf.y)) +
                         convert_int16(floor(ps->p.z * inv + REAL(0.5) * ps->nf.z));
        const lanes_t odd = spectrum_lanes(sc->spectra, sc->lanes, checker_odd_row(mat), group);
        return select(rho, odd, ST_LMASK((q & 1) != 0));
    }
#endif
    return rho;
}

/* What reaches t_max along each live lane's ray, for that lane's wavelength (transmittance_along,
 * visibility.cl): 0 behind anything opaque; through thin sheets per lane by the scalar code.
 * Counts a ray per live lane. */
inline lanes_t packet_transmittance(const SceneRefs* sc, const lanes3* o, const lanes3* d, lanes_t t_max, lmask_t live,
                                    uint group, uint* rays) {
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    lanes_t through = (lanes_t)(0);
    for (uint bits = lane_bits(live); bits;) {
        const uint l = next_lane(&bits);
        ++*rays;
        const Ray r = {lane3_of(*o, l), lane3_of(*d, l)};
        set_lane(&through, l, lane_of(transmittance_along(sc, &r, lane_of(t_max, l), group), l));
    }
    return through;
#else
    *rays += popcount_lanes(live);
    const Ray_x16 ray = {*o, *d};
    return select((lanes_t)(0), (lanes_t)(1), live & ~occluded_x16(sc, &ray, t_max, live));
#endif
}

/* The segments from every lane's surface point, offset to `side`, to its target (segment_to,
 * visibility.cl): the direction and the distance from the offset origin. */
inline lanes3 packet_segments(const lanes3* p, const lanes3* side, const lanes3* target, lanes3* origin, lanes_t* dist) {
    *origin = offset_ray_origin_x16(*p, *side);
    const lanes3 to = sub3(*target, *origin);
    *dist = sqrt(dot3(to, to));
    return scale3(to, REAL(1.0) / *dist);
}

#ifdef ST_HAS_POINT_LIGHT
/* Every point light's direct light at the lanes in `in`, reflected towards the viewer by rho / pi
 * (point_light_arriving, lights.cl, with scatter_f of a plain diffuse surface): the sum of
 * I cone through / d^2 rho / pi cos over the lights above each lane's surface. */
inline lanes_t packet_point_lights(const SceneRefs* sc, const Surface_x16* ps, lanes_t rho, uint group, lmask_t in,
                                   uint* rays) {
    lanes_t out = (lanes_t)(0);
    for (uint i = 0; i < sc->frame->point_light_count; ++i) {
        __global const StPointLight* light = sc->lights + i;
        const lanes3 at = lanes3_of(load_real3(light->position));
        const lanes3 to = sub3(at, ps->p);
        const lanes_t dist2 = dot3(to, to);
        const lanes3 l = scale3(to, rsqrt(dist2));
        const lanes_t ln = dot3(l, ps->n);
        /* spot_factor (lights.cl) across lanes */
        const lanes_t cone = cone_factor_lanes(-dot3r(l, load_real3(light->direction)), (real)light->direction[3],
                                               (real)light->cos_inner);
        const lmask_t ok = in & (ln > 0) & (dot3(l, ps->nf) > 0) & (cone > 0);
        if (!any(ok)) continue;
        lanes3 origin;
        lanes_t dist;
        const lanes3 dir = packet_segments(&ps->p, &ps->nf, &at, &origin, &dist);
        const lanes_t through = packet_transmittance(sc, &origin, &dir, dist, ok, group, rays);
        const lanes_t ii = spectrum_lanes(sc->spectra, sc->lanes, light->spectrum, group) * through * (cone / dist2);
        out += select((lanes_t)(0), ii * (rho / ST_PI) * ln, ok);
    }
    return out;
}
#endif

/* A cosine-weighted direction about each lane's n (sample_cosine_about, bsdf.cl). */
inline lanes3 packet_cosine_about(const lanes3* n, lanes_t u1, lanes_t u2) {
    /* onb (bsdf.cl) across lanes */
    const lanes_t sign = copysign((lanes_t)(1), n->z);
    const lanes_t a = REAL(-1.0) / (sign + n->z);
    const lanes_t c = n->x * n->y * a;
    const lanes3 t = {REAL(1.0) + sign * n->x * n->x * a, sign * c, -sign * n->x};
    const lanes3 b = {c, sign + n->y * n->y * a, -n->y};
    const lanes_t r = sqrt(u1);
    lanes_t cos_phi;
    const lanes_t sin_phi = sincos(REAL(2.0) * ST_PI * u2, &cos_phi);
    const lanes_t along = sqrt(fmax((lanes_t)(0), REAL(1.0) - u1));
    return normalize3(add3(add3(scale3(t, r * cos_phi), scale3(b, r * sin_phi)), scale3(*n, along)));
}

/* Leaves a diffuse surface in direction wo for the lanes in `in` (leave_surface, transport.cl):
 * lanes whose wo lies below the geometric surface, or that carry nothing, end. */
inline void packet_leave_surface(Packet* p, const Surface_x16* ps, const lanes3* wo, lmask_t in) {
    const lanes_t side = dot3(*wo, ps->nf);
    const lmask_t ok = in & (fabs(side) > 0) & ((side > 0) == (dot3(*wo, ps->n) > 0)) & (p->weight > 0);
    const lanes3 up = select3(neg3(ps->nf), ps->nf, side > 0);
    p->ray.origin = select3(p->ray.origin, offset_ray_origin_x16(ps->p, up), ok);
    p->ray.direction = select3(p->ray.direction, *wo, ok);
    p->weight = select(p->weight, (lanes_t)(0), in & ~ok);
}

#endif /* ST_PACKETS */
#endif
