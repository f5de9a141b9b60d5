/* Dispersion packets. At a dispersive interface a shared branch's lanes part: each lane's
 * refracted ray has its own direction. Rather than 16 branches that each run the 16-lane code for
 * one live lane, the refracted rays travel on as one packet, a branch at ray width 16
 * (Branch_x16, kernels/width/branch.cl): lane l of every vector is ray l, carrying wavelength l
 * alone. Every vertex after the split runs across the lanes with the same one definition as a
 * single ray (kernels/width/): intersection, mirrors and dielectrics, scattering with next-event
 * estimation and MIS, camera links and splats. Lanes that end (absorbed, escaped, rouletted,
 * totally reflected away) are masked off; a lane that never carried light (padding, no power)
 * never starts. The integrators' packet loops group the live lanes by the material they met
 * (next_material, kernels/width/branch.cl), so a vertex sees one material. Nothing is dropped and no lane is chosen
 * over another: every lane keeps its own path. A packet never needs to split again: its lanes are
 * single wavelengths, so Fresnel chooses reflection or refraction per lane (path, light), and
 * whitted, which follows both, makes a reflected packet beside the refracted one.
 *
 * ST_PACKETS is defined (by the host's flag table) for kernels of dispersive scenes with 16
 * lanes; a kernel built with ST_DISPERSION_HERO instead keeps one lane chosen
 * uniformly at a dispersive interface, weighted by the lanes it stands for (pbrt-v4's
 * TerminateSecondary): the baseline that measures what keeping every wavelength is worth
 * (docs/performance.md). */
#ifndef SPECTRACE_PACKET_CL
#define SPECTRACE_PACKET_CL

/* Part of kernels/transport.cl, which includes it where its branches and interfaces are defined. */

#ifdef ST_PACKETS
/* The refracted rays of one split, one per lane, with the state of each lane's path. */
typedef Branch_x16 Packet;

/* The packet of a shared branch's refracted rays at a dispersive interface: every lane that
 * carries light and is not totally reflected. Lanes are numbered as branches in lane order after
 * the reflected branch (which the caller numbered), so each keeps the random stream a branch of
 * its own would have. Lanes no brighter than min_weight (whitted's pruning) do not start. Written
 * into *p (a returned packet, over 1 KB, is copied). */
inline void split_to_packet(const Branch* b, const Interface* it, const Surface* s, bool radiance, real min_weight,
                            uint* next_branch, __global StCounters* c, Packet* p) {
    c->splits += 1;
    const lanes_t t = transmitted(b->weight, it->fr, it->eta, radiance);
    p->weight = select((lanes_t)(0), t, (it->c2 > 0) & (t > min_weight));
    p->ray.direction = refracted_direction_x16(lanes3_of(b->ray.direction), lanes3_of(s->n), (lanes_t)(it->cos_i), it->eta,
                                               sqrt(fmax(it->c2, (lanes_t)(0))));
    p->ray.origin = lanes3_of(offset_ray_origin(s->p, s->scale, -s->nf));
    p->depth = b->depth;
    p->lane = -1;
#if defined(ST_CAMERA_PATH_STATE) || defined(ST_PARTICLE_STATE)
    p->diffuse_depth = (lint_t)(b->diffuse_depth);
#endif
#ifdef ST_CAMERA_PATH_STATE
    p->cam.eta_scale = radiance ? b->cam.eta_scale / (it->eta * it->eta) : (lanes_t)(b->cam.eta_scale);
    p->cam.last_pdf = (lanes_t)(b->cam.last_pdf);
    p->cam.transmitted_distance = (lanes_t)(b->cam.transmitted_distance);
#ifdef ST_VISIBLE_POINTS
    p->cam.travelled = (lanes_t)(b->cam.travelled);
    p->cam.bent = (lint_t)(b->cam.bent);
#endif
#endif
#ifdef ST_PARTICLE_STATE
    p->particle.via_specular = (lint_t)(b->particle.via_specular);
    p->particle.bends = (lint_t)(b->particle.bends);
#endif
#ifdef ST_HAS_POLARISATION
    p->pol.q = it->refracted.q;
    p->pol.u = it->refracted.u;
    p->pol.v = it->refracted.v;
    p->pol.frame = lanes3_of(it->refracted.frame);
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) p->pol.rows[k][i] = it->refracted.rows[k][i];
#endif
#endif
    for (uint l = 0; l < ST_LANE_WIDTH; ++l) {
        ((uint*)&p->branch)[l] = lane_of(it->c2, l) > 0 ? (*next_branch)++ : 0u;
    }
    c->split_rays += popcount_lanes(branch_live_x16(p));
}

/* ST_RAYS_ALONE (the host's flag table, Features::rays_alone): the live rays of a packet at or
 * below which path and light trace them on one at a time (packet_ray_alone), since a packet step
 * costs several one-ray steps however few of its rays still live (docs/performance.md, "A
 * packet's last rays alone"); 0 traces a packet to its last ray's end. */
#ifndef ST_RAYS_ALONE
#error "ST_RAYS_ALONE comes from the host's flag table (host/render/features.cpp)"
#endif

/* Ray l of packet p as a one-lane branch (lane l), with its path's state: the same ray, weight,
 * random stream and depth, so that it goes on as it would have in the packet. */
inline Branch packet_ray_alone(const Packet* p, uint l) {
    Branch b;
    b.ray.origin = lane3_of(p->ray.origin, l);
    b.ray.direction = lane3_of(p->ray.direction, l);
    b.weight = select((lanes_t)(0), p->weight, lane_mask(l));
    b.depth = p->depth;
    b.lane = (int)l;
    b.branch = ((const uint*)&p->branch)[l];
#if defined(ST_CAMERA_PATH_STATE) || defined(ST_PARTICLE_STATE)
    b.diffuse_depth = lint_of(p->diffuse_depth, l);
#endif
#ifdef ST_CAMERA_PATH_STATE
    b.cam.eta_scale = lane_of(p->cam.eta_scale, l);
    b.cam.last_pdf = lane_of(p->cam.last_pdf, l);
    b.cam.transmitted_distance = lane_of(p->cam.transmitted_distance, l);
#ifdef ST_VISIBLE_POINTS
    b.cam.travelled = lane_of(p->cam.travelled, l);
    b.cam.bent = lint_of(p->cam.bent, l);
#endif
#endif
#ifdef ST_PARTICLE_STATE
    b.particle.via_specular = lint_of(p->particle.via_specular, l);
    b.particle.bends = lint_of(p->particle.bends, l);
#endif
#ifdef ST_HAS_POLARISATION
    b.pol.q = p->pol.q;
    b.pol.u = p->pol.u;
    b.pol.v = p->pol.v;
    b.pol.frame = lane3_of(p->pol.frame, l);
#ifdef ST_STOKES_ROWS
    for (int k = 0; k < 3; ++k)
        for (int i = 0; i < 4; ++i) b.pol.rows[k][i] = p->pol.rows[k][i];
#endif
#endif
    return b;
}

/* The packet's live rays, as lane bits, once no more than ST_RAYS_ALONE of them live; else 0. */
inline uint rays_left_alone(const Packet* p) {
    const uint live = lane_bits(branch_live_x16(p));
    return popcount(live) <= ST_RAYS_ALONE ? live : 0u;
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
