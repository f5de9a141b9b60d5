/* The path tracer's vertices over a ray width (kernels/ray_width.cl): emission found by a path's
 * own direction (weighted by MIS against next-event estimation), and a scattering vertex with
 * next-event estimation to every point light, to one emitting surface and to the environment
 * map, then the sampled bounce. The rays in `in` met material mat; the others are left as they were. No include guard:
 * included once per width. */

/* Direct light from every point light at a scattering point: the sum over the unshadowed lights of
 * f I/d^2 |cos|, lights behind the surface included when it transmits. wi is the arriving direction. */
inline lanes_t W(point_lights_direct)(const SceneRefs* sc, const W(Scatter)* bs, uint group, const W(Surface)* s,
                                      rvec3_t wi, rmask_t in, uint* rays) {
    lanes_t out = (lanes_t)(0);
#ifdef ST_HAS_POINT_LIGHT
    const rmask_t both_sides = W(scatter_transmits)(bs);
    for (uint i = 0; i < sc->frame->point_light_count; ++i) {
        rvec3_t l;
        rreal_t ln;
        const lanes_t ii = W(point_light_arriving)(sc, i, s->p, s->scale, s->nf, s->n, both_sides, group, in, &l, &ln, rays);
        const rmask_t lit = in & (r_carried(ii) > 0);
        ST_ADD_WHERE(out, lit, ii * W(scatter_f)(bs, wi, l, s->n), fabs(ln));
    }
#endif
    return out;
}

/* The MIS weight of emission found by the path's own sampled direction: 1 after the camera or a
 * specular interaction, or when the emitter is not one next-event estimation samples. Straight
 * passes since the last scattering vertex do not bend the ray, so the densities are those of that
 * vertex, at the whole distance from it (next-event estimation crosses the same passes). */
inline rreal_t W(emission_mis_weight)(const SceneRefs* sc, __global const StEmitter* emitters,
                                      __global const uint* shape_emitter, const W(Hit)* hit, const W(Surface)* s,
                                      const W(Branch)* b, rmask_t in) {
    rmask_t sampled = in & (b->cam.last_pdf > 0) & m_int(hit->shape >= 0);
    rint_t emitter = (rint_t)(0);
    ST_EACH_RAY(sampled) { ST_PUT_INT(emitter, (int)shape_emitter[ST_RAY_INT(hit->shape)]); }
    sampled &= m_int(emitter != 0);
    if (!m_any(sampled)) return (rreal_t)(1);
    rreal_t area = (rreal_t)(1);
    ST_EACH_RAY(sampled) { ST_PUT_REAL(area, (real)emitters[ST_RAY_INT(emitter) - 1].area); }
    const rreal_t d = b->cam.transmitted_distance + hit->t;
    const rreal_t light = W(emitter_pdf)(sc, area, d * d, v3_dot(s->nf, b->ray.direction));
    return r_select((rreal_t)(1), W(power_heuristic)(b->cam.last_pdf, light), sampled);
}

/* Next-event estimation to one emitter chosen uniformly, a point on it chosen uniformly by area,
 * weighted against the scattering's own sampling by the power heuristic. */
inline lanes_t W(emitters_direct)(const SceneRefs* sc, __global const StEmitter* emitters, const W(Scatter)* bs, uint group,
                                  const W(Surface)* s, rvec3_t wi, uint pattern, ruint_t stream, uint dim, rmask_t in,
                                  uint* rays) {
    const uint count = sc->frame->emitter_count;
    if (count == 0) return (lanes_t)(0);
    const rreal_t u = W(stream_random)(pattern, stream, dim), u1 = W(stream_random)(pattern, stream, dim + 1),
                  u2 = W(stream_random)(pattern, stream, dim + 2);
    rint_t k = (rint_t)(0), row = (rint_t)(0);
    rvec3_t y = s->p, ny = s->nf;
    rreal_t area = (rreal_t)(1);
    ST_EACH_RAY(in) {
        const uint ki = min((uint)(ST_RAY_REAL(u) * (real)count), count - 1);
        __global const StEmitter* e = emitters + ki;
        real3 yl, nyl;
        emitter_point(sc->shapes + e->shape, ST_RAY_REAL(u1), ST_RAY_REAL(u2), &yl, &nyl);
        ST_PUT_INT(k, (int)ki);
        ST_PUT_INT(row, (int)e->radiance);
        ST_PUT_REAL(area, (real)e->area);
        ST_PUT_VEC3(y, yl);
        ST_PUT_VEC3(ny, nyl);
    }
    const rmask_t front = v3_dot(v3_sub(y, s->p), s->nf) > 0;
    const W(Segment) shadow = W(segment_to)(s->p, s->scale, v3_select(v3_neg(s->nf), s->nf, front), y);
    const rvec3_t l = shadow.ray.direction;
    const rreal_t cos_x = v3_dot(l, s->n), cos_l = v3_dot(ny, l);
    rmask_t ok = in & (front | W(scatter_transmits)(bs)) & (fabs(cos_x) > 0) & ((cos_x > 0) == (v3_dot(l, s->nf) > 0)) &
                 (cos_l != 0);
    if (!m_any(ok)) return (lanes_t)(0);
    /* Stops short of the emitter, which must not shadow itself. */
    const lanes_t through = W(connect)(sc, &shadow, shadow.dist * REAL(0.9999), group, ok, rays, 0);
    ok &= r_carried(through) > 0;
    if (!m_any(ok)) return (lanes_t)(0);
    rreal_t cone = (rreal_t)(1);
    ST_EACH_RAY(ok) {
        MaterialRef m = sc->materials + sc->shapes[emitters[ST_RAY_INT(k)].shape].material;
        ST_PUT_REAL(cone, emission_cone(m, fabs(ST_RAY_REAL(cos_l))));
    }
    const rreal_t light = W(emitter_pdf)(sc, area, shadow.dist2, cos_l);
    const rreal_t bsdf = W(scatter_pdf)(bs, wi, l, s->n);
    const lanes_t le = r_spectrum(sc, row, group, ok) * cone;
    return r_select((lanes_t)(0),
                    W(scatter_f)(bs, wi, l, s->n) * le * through * (fabs(cos_x) / light * W(power_heuristic)(light, bsdf)), ok);
}

#ifdef ST_HAS_ENVIRONMENT
/* Next-event estimation to the environment map: a direction drawn by the map's importance
 * (environment_sample; a stream of its own, so that scenes without a map keep their samples),
 * weighted against the scattering's own sampling by the power heuristic. */
inline lanes_t W(environment_direct)(const SceneRefs* sc, const W(Scatter)* bs, uint group, const W(Surface)* s, rvec3_t wi,
                                     uint pattern, ruint_t stream, uint dim, rmask_t in, uint* rays) {
    if (sc->frame->environment_width == 0) return (lanes_t)(0);
    const ruint_t own = stream ^ ST_ENVIRONMENT_STREAM;
    const rreal_t u1 = W(stream_random)(pattern, own, dim), u2 = W(stream_random)(pattern, own, dim + 1);
    rvec3_t l = s->nf;
    rreal_t light = (rreal_t)(0);
    ST_EACH_RAY(in) {
        real pdf;
        const real3 d = environment_sample(sc->frame, sc->environment, ST_RAY_REAL(u1), ST_RAY_REAL(u2), &pdf);
        ST_PUT_VEC3(l, d);
        ST_PUT_REAL(light, pdf);
    }
    const rreal_t cos_x = v3_dot(l, s->n);
    const rmask_t front = v3_dot(l, s->nf) > 0;
    rmask_t ok = in & (light > 0) & (front | W(scatter_transmits)(bs)) & (fabs(cos_x) > 0) & ((cos_x > 0) == front);
    if (!m_any(ok)) return (lanes_t)(0);
    W(Segment) shadow;
    shadow.ray.origin = W(offset_ray_origin)(s->p, s->scale, v3_select(v3_neg(s->nf), s->nf, front));
    shadow.ray.direction = l;
    shadow.dist = shadow.dist2 = (rreal_t)(INFINITY);
    const lanes_t through = W(connect)(sc, &shadow, (rreal_t)(INFINITY), group, ok, rays, 0);
    ok &= r_carried(through) > 0;
    if (!m_any(ok)) return (lanes_t)(0);
    const rreal_t bsdf = W(scatter_pdf)(bs, wi, l, s->n);
    return r_select((lanes_t)(0),
                    W(scatter_f)(bs, wi, l, s->n) * W(environment_radiance)(sc, l, group, ok) * through *
                        (fabs(cos_x) / light * W(power_heuristic)(light, bsdf)),
                    ok);
}
#endif

/* The light the rays in `in` find by their own direction at a surface of material mat, added to
 * *radiance: an emitter's (the rays returned end there) or a glowing Lambert surface's (found
 * before any bounce limit: next-event estimation at the vertex before counted its share of the
 * same paths). */
inline rmask_t W(path_found_emission)(const SceneRefs* sc, __global const StEmitter* emitters,
                                      __global const uint* shape_emitter, const W(Branch)* b, const W(Hit)* hit,
                                      const W(Surface)* s, MaterialRef mat, uint group, rmask_t in, Radiance* radiance) {
#ifdef ST_HAS_EMISSIVE
    if (mat->kind == ST_MATERIAL_EMISSIVE) {
        ST_ADD_LIGHT(*radiance, in, b, b->weight * spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(mat), group),
                     (W(emission_mis_weight)(sc, emitters, shape_emitter, hit, s, b, in) *
                      W(emission_cone)(mat, -v3_dot(b->ray.direction, s->nf))));
        return in;
    }
#endif
#if defined(ST_HAS_LAMBERT) && defined(ST_HAS_EMISSIVE)
    if (lambert_emits(mat))
        ST_ADD_LIGHT(*radiance, in, b, b->weight * spectrum_lanes(sc->spectra, sc->lanes, lambert_emission_row(mat), group),
                     W(emission_mis_weight)(sc, emitters, shape_emitter, hit, s, b, in));
#endif
    return m_not(ST_ALL_RAYS);
}

/* A scattering vertex: next-event estimation to the point lights and one emitter, then the
 * direction sampled by the scattering model. Returns the rays that go on. */
inline rmask_t W(path_scatter)(const SceneRefs* sc, __global const StEmitter* emitters, W(Branch)* b, const W(Surface)* s,
                               const W(Hit)* hit, MaterialRef mat, uint group, uint pattern, ruint_t stream, uint dim,
                               rmask_t in, Radiance* radiance, uint* rays, __global StCounters* c) {
    const rmask_t deep = in & m_int(b->diffuse_depth >= (int)sc->frame->max_diffuse_depth);
    b->weight = r_select(b->weight, (lanes_t)(0), deep);
    in &= m_not(deep);
    if (!m_any(in)) return in;
    const W(Scatter) bs = W(material_scatter)(sc, mat, s, group);
    const rvec3_t wi = b->ray.direction;
#ifdef ST_VISIBLE_POINTS
    /* Seen through a mirror or glass: the light of photons that came through one too, at any of
     * their particle's scattering vertices (L S+ ... D S+ E); sppm: wherever a camera path first
     * scatters (L S+ ... D S* E). */
#ifdef ST_SPPM
    const rmask_t visible = in & m_int(b->diffuse_depth == 0);
#else
    const rmask_t visible = in & m_int(b->cam.bent != 0) & m_int(b->diffuse_depth == 0);
#endif
    c->visible_points += r_count(visible);
    ST_ADD_LIGHT(*radiance, visible, b, b->weight, W(merge_photons)(sc, &bs, s, b, group, visible));
#else
    (void)c;
#endif
    ST_ADD_LIGHT(*radiance, in, b, b->weight, W(point_lights_direct)(sc, &bs, group, s, wi, in, rays));
    ST_ADD_LIGHT(*radiance, in, b, b->weight, W(emitters_direct)(sc, emitters, &bs, group, s, wi, pattern, stream, dim + 4, in, rays));
#ifdef ST_HAS_ENVIRONMENT
    ST_ADD_LIGHT(*radiance, in, b, b->weight, W(environment_direct)(sc, &bs, group, s, wi, pattern, stream, dim, in, rays));
#endif
    rvec3_t wo;
    rmask_t delta;
    const lanes_t w = W(scatter_sample)(&bs, wi, s->n, W(stream_random)(pattern, stream, dim + 2),
                                        W(stream_random)(pattern, stream, dim), W(stream_random)(pattern, stream, dim + 1), &wo,
                                        &delta);
    b->weight = r_select(b->weight, b->weight * w, in);
    const rmask_t on = W(leave_surface)(b, s, wo, in);
    /* straight through: the last vertex's density still holds */
    b->cam.transmitted_distance = r_select(b->cam.transmitted_distance, b->cam.transmitted_distance + hit->t, on & delta);
    const rmask_t bent = on & m_not(delta);
    b->diffuse_depth = i_select(b->diffuse_depth, b->diffuse_depth + 1, bent);
    b->cam.last_pdf = r_select(b->cam.last_pdf, W(scatter_pdf)(&bs, wi, wo, s->n), bent);
    b->cam.transmitted_distance = r_select(b->cam.transmitted_distance, (rreal_t)(0), bent);
#ifdef ST_HAS_POLARISATION
    W(depolarise)(&b->pol, bent);
#endif
    return on;
}

/* One step of a camera path's rays: to the next surface, the light found there, Russian roulette
 * on the throughput without the eta^2 radiance factor, then each material's vertex. Returns the
 * rays that go on. A one-ray branch that meets a dispersive interface splits (cross_dielectric):
 * its reflection waits on the stack, its refracted lanes become the packet *split (*split_made)
 * and the branch ends; a packet's lanes each choose by their own Fresnel reflectance. */
inline rmask_t W(path_step)(const SceneRefs* sc, __global const StEmitter* emitters, __global const uint* shape_emitter,
                            W(Branch)* b, uint group, uint pattern, uint sample_index, uint dim, BranchStack* stack,
                            Packet* split, bool* split_made, Radiance* radiance, uint* rays, __global StCounters* c) {
    const ruint_t stream = ST_PATH_STREAM(sample_index, b->branch);
    W(Hit) hit;
    W(Surface) s;
    const rmask_t met = W(camera_next_surface)(sc, b, group, &hit, &s, rays, radiance);
    if (!m_any(met)) return met;
    MaterialRef mat;
    rmask_t in;
#ifdef ST_HAS_EMISSIVE
    for (W(MaterialGroups) g = W(material_groups)(met); W(next_material)(sc, &s, &g, &mat, &in);) {
        const rmask_t ended = W(path_found_emission)(sc, emitters, shape_emitter, b, &hit, &s, mat, group, in, radiance);
        b->weight = r_select(b->weight, (lanes_t)(0), ended);
    }
#endif
    if (b->depth >= sc->frame->max_depth) return m_not(ST_ALL_RAYS);
    const rmask_t live = W(survives_roulette)(b, b->cam.eta_scale, REAL(1.0), pattern, stream, dim + 3, W(branch_live)(b));
    ++b->depth;
    for (W(MaterialGroups) g = W(material_groups)(live); W(next_material)(sc, &s, &g, &mat, &in);) {
        if (scatters(mat->kind)) {
            W(path_scatter)(sc, emitters, b, &s, &hit, mat, group, pattern, stream, dim, in, radiance, rays, c);
            continue;
        }
#ifdef ST_HAS_POLARISER
        if (is_polariser(mat)) {
            /* Straight through, as a sheet's specular transmission: the last vertex's density still holds. */
            W(pass_polariser)(sc, b, &s, mat, group, true, in);
            b->cam.transmitted_distance = r_select(b->cam.transmitted_distance, b->cam.transmitted_distance + hit.t, in);
            continue;
        }
#endif
        b->cam.last_pdf = r_select(b->cam.last_pdf, (rreal_t)(0), in);
#ifdef ST_VISIBLE_POINTS
        b->cam.bent = i_select(b->cam.bent, (rint_t)(1), in);
#endif
#ifdef ST_HAS_MIRROR
        if (mat->kind == ST_MATERIAL_MIRROR) {
            W(reflect_at_mirror)(sc, b, &s, mat, group, true, in);
            continue;
        }
#endif
#ifdef ST_HAS_DIELECTRIC
        if (mat->kind == ST_MATERIAL_DIELECTRIC) {
#if ST_RAY_WIDTH == 1
            *split_made = cross_dielectric(stack->items, &stack->top, &stack->next_branch, b, sc, &s, group, pattern, stream,
                                           dim + 2, true, c, split) == ST_SPLIT;
            if (*split_made) return 0;
#else
            const W(Interface) it = W(branch_interface)(sc, mat, &s, b, group, true);
            W(choose_fresnel)(b, &it, &s, W(stream_random)(pattern, stream, dim + 2), true, in);
#endif
            continue;
        }
#endif
        b->weight = r_select(b->weight, (lanes_t)(0), in); /* not rendered here (the host rejects it) */
    }
    return W(branch_live)(b);
}
