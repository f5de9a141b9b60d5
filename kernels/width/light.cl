/* The light tracer's vertices over a ray width (kernels/ray_width.cl): a surface point's link to
 * the camera and its splat, and a particle's scattering vertex. The rays in `in` met material mat;
 * the others are left as they were. No include guard: included once per width. */

/* The connection of surface points to the camera: the direction to it and the factor that turns f
 * times the particle's power into a splat, cos(theta_x) / (d^2 cos^3(theta_c) A_pixel). */
typedef struct {
    rmask_t visible;
    rvec3_t wo;
    rreal_t factor;
    lanes_t through; /* the specular transmittance of the sheets on the way */
    rint_t pixel;    /* the pixel the point projects to */
#ifdef ST_POLARISED_OUTPUT
    W(SheetState) state; /* what polarisers on the way did (kernels/width/visibility.cl) */
#endif
} W(CameraLink);

inline W(CameraLink) W(connect_camera)(const SceneRefs* sc, rvec3_t p, rreal_t scale, rvec3_t nf, uint group, rmask_t in, uint* rays) {
    __constant const StFrame* frame = sc->frame;
    W(CameraLink) link;
    const real3 cam = load_real3c(frame->origin);
    const rvec3_t w = v3_sub(RVEC3(cam), p);
    const rreal_t dist2 = v3_dot(w, w);
    const rreal_t dist = sqrt(dist2);
    link.wo = v3_div(w, dist);
    const rreal_t cos_x = v3_dot(nf, link.wo); /* <= 0: the camera is on the other side */
    const real3 h = load_real3c(frame->horizontal), v = load_real3c(frame->vertical), tl = load_real3c(frame->top_left);
    const real3 forward = tl + REAL(0.5) * (h + v); /* unit: the image plane lies at distance 1 */
    const rreal_t cos_c = -v3_dotr(link.wo, forward);
    const rvec3_t q = v3_sub(v3_div(v3_neg(link.wo), cos_c), RVEC3(tl));
    const rreal_t s = v3_dotr(q, h) / dot(h, h), t = v3_dotr(q, v) / dot(v, v);
    link.visible = in & (cos_x > 0) & (cos_c > 0) & (s >= 0) & (s < 1) & (t >= 0) & (t < 1);
    if (!m_any(link.visible)) return link;
    const W(Segment) shadow = W(segment_to)(p, scale, nf, RVEC3(cam));
#ifdef ST_POLARISED_OUTPUT
    link.through = W(connect)(sc, &shadow, shadow.dist, group, link.visible, rays, &link.state);
#else
    link.through = W(connect)(sc, &shadow, shadow.dist, group, link.visible, rays, 0);
#endif
    link.visible &= r_carried(link.through) > 0;
    const real pixel_area = length(h) * length(v) / (real)(frame->width * frame->height);
    link.factor = cos_x / (dist2 * cos_c * cos_c * cos_c * pixel_area);
    const rint_t px = min(r_to_int(s * (real)frame->width), (rint_t)((int)frame->width - 1));
    const rint_t py = min(r_to_int(t * (real)frame->height), (rint_t)((int)frame->height - 1));
    link.pixel = py * (int)frame->width + px;
    return link;
}

/* Adds c (per lane, in fixed point) to the linked pixels of the plane of splats at dst: one
 * ray's every lane to its pixel, a packet's ray l's lane l to ray l's pixel. any_sign: a Stokes
 * component S1..S3. Returns the lanes that must not reach the image. */
inline uint W(splat_plane)(volatile __global long* dst, const SceneRefs* sc, const W(CameraLink)* link, lanes_t c, bool any_sign) {
    uint bad = 0;
#if ST_RAY_WIDTH == 1
    dst += (size_t)link->pixel * sc->lanes;
    for (uint l = 0; l < ST_LANE_WIDTH; ++l) bad += any_sign ? add_signed_splat(dst + l, lane_of(c, l)) : add_splat(dst + l, lane_of(c, l));
#else
    for (uint bits = lane_bits(link->visible); bits;) {
        const uint l = next_lane(&bits);
        volatile __global long* at = dst + (size_t)lint_of(link->pixel, l) * sc->lanes + l;
        bad += any_sign ? add_signed_splat(at, lane_of(c, l)) : add_splat(at, lane_of(c, l));
    }
#endif
    return bad;
}

/* Adds value (per lane) to the linked pixels, in fixed point. A lane that is NaN, infinite or too
 * large for the fixed point never reaches the image: it is counted (a bug to report). With
 * polarised output, the light's Stokes components S1..S3 in the camera's frame to their planes:
 * light leaves a scattering vertex unpolarised, so only polarisers on the link polarise it. */
inline void W(splat)(__global long* splats, const SceneRefs* sc, const W(CameraLink)* link, uint group, lanes_t value,
                     __global StCounters* counter) {
    const lanes_t c = value * link->through * (link->factor * ST_SPLAT_SCALE);
    volatile __global long* dst = (volatile __global long*)splats + (size_t)group * ST_LANE_WIDTH;
    uint bad = W(splat_plane)(dst, sc, link, c, false);
#if defined(ST_POLARISED_OUTPUT) && defined(ST_HAS_POLARISER)
    W(Polarisation) p = link->state;
    if (max_lane(fabs(p.q) + fabs(p.u) + fabs(p.v)) > 0) { /* else no polariser polarised it */
        W(to_camera_frame)(&p, sc->frame, link->wo, link->visible);
        const size_t plane = (size_t)sc->frame->width * sc->frame->height * sc->lanes;
        bad += W(splat_plane)(dst + plane, sc, link, c * p.q, true);
        bad += W(splat_plane)(dst + 2 * plane, sc, link, c * p.u, true);
        bad += W(splat_plane)(dst + 3 * plane, sc, link, c * p.v, true);
    }
#endif
    if (bad) counter->nonfinite += bad;
}

/* A mirror or dielectric met by the rays in `in`: the first bend decides hybrid ownership
 * (specular transmission straight through, before it, is crossed by the path tracer's shadow rays
 * too). */
inline void W(note_specular_bend)(W(Branch)* b, rmask_t in) {
    b->particle.via_specular = i_select(b->particle.via_specular, (rint_t)(1), in & m_int(b->particle.bends == 0));
    b->particle.bends = i_select(b->particle.bends, b->particle.bends + 1, in);
}

/* Particles at a scattering vertex: their connection to the camera (when they own the light, see
 * ST_HYBRID in light.cl), then the direction sampled by the scattering model. Returns the rays
 * that go on. */
inline rmask_t W(particle_scatter)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                   uint pattern, ruint_t stream, uint dim, rmask_t in, __global long* splats,
                                   __global StCounters* counter, uint* rays) {
    __constant const StFrame* frame = sc->frame;
    const rmask_t deep = in & m_int(b->diffuse_depth >= (int)frame->max_diffuse_depth);
    b->weight = r_select(b->weight, (lanes_t)(0), deep);
    in &= m_not(deep);
    if (!m_any(in)) return in;
#ifdef ST_HYBRID
    /* Hybrid: a particle whose first bend is diffuse is the path tracer's; passing straight
     * through decides nothing (the particle goes on, still unowned). */
    const rmask_t owned = in & m_int(b->particle.via_specular != 0);
#else
    const rmask_t owned = in;
#endif
#ifdef ST_PHOTON_DEPOSITS
    /* Every scattering vertex after a specular first bend: a photon for camera paths that see it
     * through a mirror or glass (L S+ (D|S)* D S+ E); its link to the camera below is ours as ever. */
    W(deposit_photons)(sc, b, s, group, owned);
#endif
    const W(Scatter) bs = W(material_scatter)(sc, mat, s, group);
    const rvec3_t wi = b->ray.direction;
    /* Shading normals: particles arrive with the geometric cosine in their density, while the
     * scattering integral wants the shading one (and leave with the geometric one, below): the
     * adjoint BSDF correction of Veach (1997, sec. 5.3). Exactly 1 where the shading normal is the
     * geometric one: only meshes have others. */
#ifdef ST_HAS_MESH
    const rreal_t cos_in = fabs(v3_dot(wi, s->nf));
    const rreal_t in_shading = r_select((rreal_t)(0), fabs(v3_dot(wi, s->n)) / cos_in, cos_in > 0);
#else
    const rreal_t in_shading = (rreal_t)(1);
#endif
#ifndef ST_SPPM /* sppm: the photons carry the light to the camera instead */
    if (m_any(owned)) {
        /* Towards the camera from the side it is on (either side of a sheet that transmits). */
        const rmask_t behind = W(scatter_transmits)(&bs) & (v3_dot(v3_sub(RVEC3(load_real3c(frame->origin)), s->p), s->nf) < 0);
        const W(CameraLink) link = W(connect_camera)(sc, s->p, s->scale, v3_select(s->nf, v3_neg(s->nf), behind), group, owned, rays);
        if (m_any(link.visible))
            W(splat)(splats, sc, &link, group, b->weight * (in_shading * W(scatter_f)(&bs, wi, link.wo, s->n)), counter);
    }
#endif
    rvec3_t wo;
    rmask_t delta;
    lanes_t w = b->weight * W(scatter_sample)(&bs, wi, s->n, W(stream_random)(pattern, stream, dim + 2),
                                              W(stream_random)(pattern, stream, dim), W(stream_random)(pattern, stream, dim + 1),
                                              &wo, &delta);
#ifdef ST_HAS_MESH
    const rreal_t cos_out = fabs(v3_dot(wo, s->n));
    w = r_select(w * r_select((rreal_t)(0), in_shading * (fabs(v3_dot(wo, s->nf)) / cos_out), cos_out > 0), w, delta);
#endif
    b->weight = r_select(b->weight, w, in);
    b->particle.bends = i_select(b->particle.bends, b->particle.bends + 1, in & m_not(delta));
    /* first bend diffuse: the path tracer's share */
    const rmask_t given_away = in & m_not(owned) & m_not(delta);
    b->weight = r_select(b->weight, (lanes_t)(0), given_away);
    const rmask_t on = W(leave_surface)(b, s, wo, in & m_not(given_away));
    b->diffuse_depth = i_select(b->diffuse_depth, b->diffuse_depth + 1, on & m_not(delta));
#ifdef ST_HAS_POLARISATION
    W(depolarise)(&b->pol, on & m_not(delta));
#endif
    return on;
}

/* One step of particles: to the next surface (emitters absorb), Russian roulette on the power
 * relative to what the particle started with, then each material's vertex. Returns the rays that
 * go on. A one-ray branch that meets a dispersive interface splits (cross_dielectric, as in
 * path_step); power crosses without the eta^2 factor of radiance. */
inline rmask_t W(light_step)(const SceneRefs* sc, W(Branch)* b, uint group, uint pattern, real start_power, uint dim,
                             BranchStack* stack, Packet* split, bool* split_made, __global long* splats, uint* rays,
                             __global StCounters* c) {
    const ruint_t stream = ST_PARTICLE_STREAM(b->branch);
    W(Hit) hit;
    W(Surface) s;
    const rmask_t met = W(next_surface)(sc, b, group, &hit, &s, rays);
    b->weight = r_select(b->weight, (lanes_t)(0), m_not(met));
    if (!m_any(met)) return met;
    MaterialRef mat;
    rmask_t in;
#ifdef ST_HAS_EMISSIVE
    for (W(MaterialGroups) g = W(material_groups)(met); W(next_material)(sc, &s, &g, &mat, &in);)
        if (mat->kind == ST_MATERIAL_EMISSIVE) b->weight = r_select(b->weight, (lanes_t)(0), in);
#endif
    if (b->depth >= sc->frame->max_depth) return m_not(ST_ALL_RAYS);
    const rmask_t live = W(survives_roulette)(b, (rreal_t)(1), start_power, pattern, stream, dim + 3, W(branch_live)(b));
    ++b->depth;
    for (W(MaterialGroups) g = W(material_groups)(live); W(next_material)(sc, &s, &g, &mat, &in);) {
        if (scatters(mat->kind)) {
            W(particle_scatter)(sc, b, &s, mat, group, pattern, stream, dim, in, splats, c, rays);
            continue;
        }
#ifdef ST_HAS_POLARISER
        if (is_polariser(mat)) {
            W(pass_polariser)(sc, b, &s, mat, group, false, in); /* straight through: decides no ownership */
            continue;
        }
#endif
        if (mat->kind != ST_MATERIAL_MIRROR && mat->kind != ST_MATERIAL_DIELECTRIC) {
            b->weight = r_select(b->weight, (lanes_t)(0), in); /* not rendered here (the host rejects it) */
            continue;
        }
        W(note_specular_bend)(b, in);
        if (mat->kind == ST_MATERIAL_MIRROR) {
            W(reflect_at_mirror)(sc, b, &s, mat, group, false, in);
            continue;
        }
#if ST_RAY_WIDTH == 1
        *split_made = cross_dielectric(stack->items, &stack->top, &stack->next_branch, b, sc, &s, group, pattern, stream, dim + 2,
                                       false, c, split) == ST_SPLIT;
        if (*split_made) return 0;
#else
        const W(Interface) it = W(branch_interface)(sc, mat, &s, b, group, false);
        W(choose_fresnel)(b, &it, &s, W(stream_random)(pattern, stream, dim + 2), false, in);
#endif
    }
    return W(branch_live)(b);
}
