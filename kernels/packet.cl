/* Dispersion packets. At a dispersive interface a shared branch's lanes part: each lane's
 * refracted ray has its own direction. Rather than 16 branches that each run the 16-lane code for
 * one live lane, the refracted rays travel on as one packet: lane l of every vector is ray l
 * (carrying wavelength l alone), traced together (kernels/packet_geometry.cl), with the specular
 * interactions that follow (mirror, dielectric: Fresnel, Snell, total internal reflection) done
 * across the lanes too. Lanes that end (absorbed, escaped, rouletted, totally reflected away)
 * are masked off; a lane that never carried light (padding, no power) never starts. At a
 * scattering surface (next-event estimation, camera connections, sampling a direction) each lane
 * runs the scalar code of its integrator as a one-lane branch (packet_lane), so that code has
 * one definition. Nothing is dropped and no lane is chosen over another: every lane keeps its
 * own path. A packet never needs to split again: its lanes are single wavelengths, so Fresnel
 * chooses reflection or refraction per lane (path, light), and whitted, which follows both, makes
 * a reflected packet beside the refracted one.
 *
 * ST_PACKETS is defined for kernels of dispersive scenes (ST_HAS_DISPERSION) with 16 lanes; a
 * kernel built with ST_DISPERSION_HERO instead keeps one lane chosen uniformly at a dispersive
 * interface, weighted by the lanes it stands for (pbrt-v4's TerminateSecondary): the baseline
 * that measures what keeping every wavelength is worth (docs/performance.md). */
#ifndef SPECTRACE_PACKET_CL
#define SPECTRACE_PACKET_CL

/* Part of kernels/transport.cl, which includes it where its branches and interfaces are defined. */

#ifdef ST_PACKETS
#include "packet_geometry.cl"

/* The refracted rays of one split, one per lane, with the state of each lane's path. */
typedef struct {
    lanes3 o, d;
    lanes_t weight;        /* lane l's weight in its own wavelength; 0: the lane has ended */
    uint depth;            /* interactions so far: every live lane takes one per step */
    lint_t diffuse_depth;
    uint16 branch;         /* lane l's branch number (names its random stream) */
    lanes_t eta_scale, last_pdf, transmitted_distance; /* CameraPathState per lane */
    lint_t via_specular, bends;                        /* ParticleState per lane */
} Packet;

/* Where each live lane's ray met a surface (Surface, transport.cl, per lane). */
typedef struct {
    lanes3 p, nf, n;
    lint_t front;    /* -1 where the ray arrived on the geometric normal's side */
    lint_t material; /* index, or -1 for a lane that met nothing */
} PacketSurface;

inline lmask_t packet_live(const Packet* p) { return p->weight > 0; }

/* The lanes' uniform numbers for dimension dim of each lane's stream (stream_random, transport.cl). */
inline lanes_t packet_random(uint pattern, uint16 streams, uint dim) {
    const uint16 h = hash_combine_lanes(hash_combine_lanes((uint16)(pattern), streams), (uint16)(dim));
    return convert_lanes(h >> 8) * REAL(5.9604644775390625e-8);
}

/* Lane l as the one-lane branch of transport.cl. */
inline Branch packet_lane(const Packet* p, uint l) {
    Branch b;
    b.ray.origin = lane3_of(p->o, l);
    b.ray.direction = lane3_of(p->d, l);
    b.weight = select((lanes_t)(0), p->weight, lane_mask(l));
    b.depth = p->depth;
    b.diffuse_depth = (uint)lint_of(p->diffuse_depth, l);
    b.lane = (int)l;
    b.branch = ((const uint*)&p->branch)[l];
    b.cam.eta_scale = lane_of(p->eta_scale, l);
    b.cam.last_pdf = lane_of(p->last_pdf, l);
    b.cam.transmitted_distance = lane_of(p->transmitted_distance, l);
    b.particle.via_specular = lint_of(p->via_specular, l) != 0;
    b.particle.bends = (uint)lint_of(p->bends, l);
    return b;
}

/* Stores a one-lane branch back into lane l (alive: it goes on; else the lane ends). */
inline void packet_store_lane(Packet* p, uint l, const Branch* b, bool alive) {
    set_lane3(&p->o, l, b->ray.origin);
    set_lane3(&p->d, l, b->ray.direction);
    set_lane(&p->weight, l, alive ? lane_of(b->weight, l) : REAL(0.0));
    set_lint(&p->diffuse_depth, l, (int)b->diffuse_depth);
    set_lane(&p->eta_scale, l, b->cam.eta_scale);
    set_lane(&p->last_pdf, l, b->cam.last_pdf);
    set_lane(&p->transmitted_distance, l, b->cam.transmitted_distance);
    set_lint(&p->via_specular, l, b->particle.via_specular ? 1 : 0);
    set_lint(&p->bends, l, (int)b->particle.bends);
}

/* The packet of a shared branch's refracted rays at a dispersive interface: every lane that
 * carries light and is not totally reflected. Lanes are numbered as branches in lane order after
 * the reflected branch (which the caller numbered), so each keeps the random stream a branch of
 * its own would have. Lanes no brighter than min_weight (whitted's pruning) do not start. */
inline Packet split_to_packet(const Branch* b, const Interface* it, const Surface* s, bool radiance, real min_weight,
                              uint* next_branch, __global StCounters* c) {
    c->splits += 1;
    Packet p;
    const lanes_t t = transmitted(b->weight, it, radiance);
    p.weight = select((lanes_t)(0), t, (it->c2 > 0) & (t > min_weight));
    const lanes3 d = lanes3_of(b->ray.direction), n = lanes3_of(s->n);
    const lanes_t cos_t = sqrt(fmax(it->c2, (lanes_t)(0)));
    p.d = normalize3(add3(scale3(d, it->eta), scale3(n, it->eta * it->cos_i - cos_t)));
    p.o = lanes3_of(offset_ray_origin(s->p, -s->nf));
    p.depth = b->depth;
    p.diffuse_depth = (lint_t)((int)b->diffuse_depth);
    p.eta_scale = radiance ? b->cam.eta_scale / (it->eta * it->eta) : (lanes_t)(b->cam.eta_scale);
    p.last_pdf = (lanes_t)(b->cam.last_pdf);
    p.transmitted_distance = (lanes_t)(b->cam.transmitted_distance);
    p.via_specular = (lint_t)(b->particle.via_specular ? 1 : 0);
    p.bends = (lint_t)((int)b->particle.bends);
    for (uint l = 0; l < ST_LANE_WIDTH; ++l) {
        ((uint*)&p.branch)[l] = lane_of(it->c2, l) > 0 ? (*next_branch)++ : 0u;
    }
    c->split_rays += popcount_lanes(packet_live(&p));
    return p;
}

/* Surface lane l as the scalar Surface of transport.cl. */
inline Surface packet_surface_lane(const SceneRefs* sc, const PacketSurface* ps, uint l) {
    Surface s;
    s.p = lane3_of(ps->p, l);
    s.nf = lane3_of(ps->nf, l);
    s.n = lane3_of(ps->n, l);
    s.front = lint_of(ps->front, l) != 0;
    s.mat = sc->materials + lint_of(ps->material, l);
    return s;
}

/* Finds every live lane's next surface; lanes that leave the scene end (their escape is added by
 * the caller first: *escaped). The surface is surface_at's (transport.cl) across lanes; each hit
 * point is put back on its surface (surface_point, in lane form), a lane that met a triangle takes
 * its normals from the scalar code, and so does the attenuation of the segment travelled. Counts
 * one ray per live lane. */
inline PacketSurface packet_next_surface(const SceneRefs* sc, Packet* p, uint group, PacketHit* hit, lmask_t* escaped,
                                         uint* rays) {
    const lmask_t live = packet_live(p);
    *rays += popcount_lanes(live);
    *hit = packet_intersect(sc, &p->o, &p->d, live, (lanes_t)(INFINITY));
    const lint_t on_shape = ST_IMASK(live) & (hit->shape >= 0);
    const lmask_t met = live & ST_LMASK(on_shape | (hit->triangle >= 0));
    *escaped = live & ~met;
    PacketSurface ps;
    ps.material = select((lint_t)(-1), hit->material, ST_IMASK(met));
    ps.p = add3(p->o, scale3(p->d, select((lanes_t)(0), hit->t, met)));
    /* surface_point (geometry.cl) across lanes: each shape's hit point back on its surface (a
     * triangle's below, by the scalar code). */
    const lmask_t sphere = ST_LMASK(hit->sphere);
    const lanes3 on_plane = sub3(ps.p, scale3(hit->normal, dot3(hit->normal, ps.p) - hit->param));
    const lanes3 on_sphere = add3(hit->centre, scale3(normalize3(sub3(ps.p, hit->centre)), hit->param));
    ps.p = select3(ps.p, select3(on_plane, on_sphere, sphere), met & ST_LMASK(on_shape));
    const lanes3 ng = select3(hit->normal, normalize3(sub3(ps.p, hit->centre)), ST_LMASK(hit->sphere));
    const lmask_t front = dot3(ng, p->d) < 0;
    ps.front = ST_IMASK(front);
    ps.nf = select3(neg3(ng), ng, front);
    ps.n = ps.nf;
#if defined(ST_HAS_MESH) || defined(ST_HAS_ATTENUATION)
    for (uint bits = lane_bits(met); bits;) {
        const uint l = next_lane(&bits);
        const Hit h = packet_hit_lane(hit, l);
        const Ray ray = {lane3_of(p->o, l), lane3_of(p->d, l)};
#ifdef ST_HAS_MESH
        if (h.triangle >= 0) {
            const Surface s = surface_at(sc, &ray, &h);
            set_lane3(&ps.p, l, s.p);
            set_lane3(&ps.nf, l, s.nf);
            set_lane3(&ps.n, l, s.n);
            set_lint(&ps.front, l, s.front ? -1 : 0);
            set_lint(&ps.material, l, (int)(s.mat - sc->materials));
        }
#endif
#ifdef ST_HAS_ATTENUATION
        const Surface s = packet_surface_lane(sc, &ps, l);
        lanes_t w = select((lanes_t)(0), p->weight, lane_mask(l));
        attenuate(sc, &s, h.t, group, &w);
        set_lane(&p->weight, l, lane_of(w, l));
#endif
    }
#endif
    return ps;
}

/* The live lanes that met material m, taken out of *todo; m is the first such lane's. */
inline lint_t next_material_group(lint_t* todo, const PacketSurface* ps, uint* m) {
    uint bits = lane_bits(ST_LMASK(*todo));
    *m = (uint)lint_of(ps->material, next_lane(&bits));
    const lint_t same = *todo & (ps->material == (int)*m);
    *todo &= ~same;
    return same;
}

/* A mirror, across the lanes in `in` (reflect_at_mirror, transport.cl). */
inline void packet_mirror(const SceneRefs* sc, Packet* p, const PacketSurface* ps, MaterialRef mat, uint group, lmask_t in) {
    const lanes_t r = spectrum_lanes(sc->spectra, sc->lanes, reflectance_row(mat), group);
    p->weight = select(p->weight, p->weight * r, in);
    const lanes3 d = normalize3(sub3(p->d, scale3(ps->n, REAL(2.0) * dot3(p->d, ps->n))));
    p->d = select3(p->d, d, in);
    p->o = select3(p->o, offset_origins(ps->p, ps->nf), in);
}

/* A dielectric interface as each lane sees it (Interface, transport.cl, per lane). */
typedef struct {
    lanes_t eta, fr, c2, cos_i;
} PacketInterface;

inline PacketInterface packet_interface(const SceneRefs* sc, const Packet* p, const PacketSurface* ps, MaterialRef mat,
                                        uint group) {
    PacketInterface it;
    const lanes_t n_in = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_inside_row(mat), group);
    const lanes_t n_out = spectrum_lanes(sc->spectra, sc->lanes, dielectric_index_outside_row(mat), group);
    it.eta = select(n_in / n_out, n_out / n_in, ST_LMASK(ps->front));
    it.cos_i = fmin((lanes_t)(1), fmax((lanes_t)(0), -dot3(p->d, ps->n)));
    it.fr = fresnel_dielectric(it.cos_i, it.eta);
    it.c2 = cos_t_squared(it.cos_i, it.eta);
    return it;
}

/* The mirror and refracted directions and origins of every lane at the interface. */
inline lanes3 packet_reflected(const Packet* p, const PacketSurface* ps) {
    return normalize3(sub3(p->d, scale3(ps->n, REAL(2.0) * dot3(p->d, ps->n))));
}
inline lanes3 packet_refracted(const Packet* p, const PacketSurface* ps, const PacketInterface* it) {
    const lanes_t cos_t = sqrt(fmax(it->c2, (lanes_t)(0)));
    return normalize3(add3(scale3(p->d, it->eta), scale3(ps->n, it->eta * it->cos_i - cos_t)));
}

/* The refracted weight per lane: (1 - F), times eta^2 for radiance (transmitted, transport.cl). */
inline lanes_t packet_transmitted(lanes_t w, const PacketInterface* it, bool radiance) {
    const lanes_t t = w * ((lanes_t)(1) - it->fr);
    return radiance ? t * it->eta * it->eta : t;
}

/* Sampled transport (path, light) at a dielectric, across the lanes in `in`: each lane reflects
 * with its own Fresnel probability (always under total internal reflection) or refracts
 * (choose_fresnel, transport.cl). */
inline void packet_choose_fresnel(Packet* p, const PacketSurface* ps, const PacketInterface* it, lanes_t u, bool radiance,
                                  lmask_t in) {
    const lmask_t refl = in & ((it->c2 <= 0) | (u < it->fr));
    const lmask_t refr = in & ~refl;
    const lanes_t w_refl = p->weight * (it->fr / fmax(it->fr, (lanes_t)(1e-30)));
    const lanes_t w_refr = packet_transmitted(p->weight, it, radiance) / ((lanes_t)(1) - it->fr);
    p->weight = select(select(p->weight, w_refr, refr), w_refl, refl);
    if (radiance) p->eta_scale = select(p->eta_scale, p->eta_scale / (it->eta * it->eta), refr);
    p->d = select3(select3(p->d, packet_refracted(p, ps, it), refr), packet_reflected(p, ps), refl);
    p->o = select3(select3(p->o, offset_origins(ps->p, neg3(ps->nf)), refr), offset_origins(ps->p, ps->nf), refl);
}

/* Russian roulette per lane after ST_RR_START interactions (survives_roulette, transport.cl). */
inline void packet_roulette(Packet* p, lanes_t scale, real reference, uint pattern, uint16 streams, uint dim, lmask_t in) {
    if (p->depth < ST_RR_START) return;
    const lanes_t q = fmin((lanes_t)(0.95), p->weight * scale / reference);
    const lmask_t survive = packet_random(pattern, streams, dim) < q;
    p->weight = select(p->weight, select((lanes_t)(0), p->weight / q, survive), in);
}
#else
typedef struct {
    uint none;
} Packet; /* a build without packets passes none */
#endif /* ST_PACKETS */

#ifdef ST_DISPERSION_HERO
/* The hero lane's choice draws from a stream of its own beside the branch's. */
#define ST_HERO_STREAM 0x632be5abu

/* The hero baseline: one of the lanes that refract, chosen with uniform number u, goes on alone
 * with its weight times their count (an unbiased estimate of all of them); the others end. */
inline void keep_hero_lane(Branch* b, const Interface* it, real u, __global StCounters* c) {
    const lmask_t cand = (it->c2 > 0) & (b->weight > 0);
    uint count = 0;
    for (uint l = 0; l < ST_LANE_WIDTH; ++l) count += lane_of(it->c2, l) > 0 && lane_of(b->weight, l) > 0;
    if (count == 0) return; /* every lane is totally reflected: the branch stays shared */
    uint pick = min((uint)(u * (real)count), count - 1);
    for (uint l = 0; l < ST_LANE_WIDTH; ++l) {
        if (!(lane_of(it->c2, l) > 0 && lane_of(b->weight, l) > 0)) continue;
        if (pick-- == 0) {
            c->split_rays += 1;
            b->lane = (int)l;
            b->weight = select((lanes_t)(0), b->weight * (real)count, lane_mask(l) & cand);
            return;
        }
    }
}
#endif

#endif
