/* The whitted integrator's non-specular vertices over a ray width (kernels/ray_width.cl). The rays
 * in `in` met material mat; the others are left as they were. No include guard: included once
 * per width. */

/* Emission seen directly: the rays returned end there. */
inline rmask_t W(whitted_emission)(const SceneRefs* sc, const W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                   rmask_t in, Radiance* radiance) {
#ifdef ST_HAS_EMISSIVE
    if (mat->kind == ST_MATERIAL_EMISSIVE) {
        ST_ADD_LIGHT(*radiance, in, b, b->weight * spectrum_lanes(sc->spectra, sc->lanes, emissive_radiance_row(mat), group),
                     W(emission_cone)(mat, -v3_dot(b->ray.direction, s->nf)));
        return in;
    }
#endif
    return m_not(ST_ALL_RAYS);
}

/* The light leaving a non-specular surface towards the viewer (shade_local), and the rays that go
 * on straight through a mixed transmitter (weighted by its specular transmittance; they take one
 * interaction, counted by the caller). */
inline rmask_t W(whitted_shade)(const SceneRefs* sc, W(Branch)* b, const W(Surface)* s, MaterialRef mat, uint group,
                                real min_weight, rmask_t in, Radiance* radiance, uint* rays) {
    ST_ADD_LIGHT(*radiance, in, b, b->weight, W(shade_local)(sc, mat, group, s, v3_neg(b->ray.direction), in, rays));
#ifdef ST_HAS_SPECULAR_TRANSMISSION
    if (has_specular_transmission(mat) && b->depth < sc->frame->max_depth) {
        b->weight = r_select(b->weight, b->weight * W(surface_spectrum)(sc, sheet_specular_transmittance_row(mat), group, s), in);
        b->ray.origin = v3_select(b->ray.origin, W(offset_ray_origin)(s->p, s->scale, v3_neg(s->nf)), in);
        return in & (r_carried(b->weight) > min_weight);
    }
#endif
    return m_not(ST_ALL_RAYS);
}

/* One step of whitted's rays: to the next surface, then each material's interaction: emission
 * seen, a mirror's reflection, a dielectric's reflected part (into *refl, made at the first one:
 * *reflects) and refracted part, or local shading (and straight on through a mixed transmitter).
 * Every ray that goes on took one interaction; rays no brighter than min_weight end. Returns the
 * rays that go on. A one-ray branch that meets a dispersive interface splits: its refracted lanes
 * become the packet *split (*split_made) and the branch ends. */
inline rmask_t W(whitted_step)(const SceneRefs* sc, W(Branch)* b, uint group, uint pattern, real min_weight, W(Branch)* refl,
                               bool* reflects, Packet* split, bool* split_made, Radiance* radiance, uint* rays,
                               __global StCounters* c) {
    W(Hit) hit;
    W(Surface) s;
    const rmask_t met = W(camera_next_surface)(sc, b, group, &hit, &s, rays, radiance);
    if (!m_any(met)) return met;
    const bool deep = b->depth >= sc->frame->max_depth;
    MaterialRef mat;
    rmask_t in;
    for (W(MaterialGroups) g = W(material_groups)(met); W(next_material)(sc, &s, &g, &mat, &in);) {
        if (mat->kind == ST_MATERIAL_MIRROR || mat->kind == ST_MATERIAL_DIELECTRIC) {
            if (deep) {
                b->weight = r_select(b->weight, (lanes_t)(0), in);
            } else if (mat->kind == ST_MATERIAL_MIRROR) {
                W(reflect_at_mirror)(sc, b, &s, mat, group, true, in);
            } else {
                const W(Interface) it = W(branch_interface)(sc, mat, &s, b, group, true);
                if (!*reflects) {
                    *refl = *b;
                    refl->weight = (lanes_t)(0);
                    *reflects = true;
                }
                W(take_reflection)(refl, b, &it, &s, in);
#if ST_RAY_WIDTH == 1 && defined(ST_PACKETS)
                if (b->lane < 0 && (mat->flags & ST_MATERIAL_DISPERSIVE)) {
                    /* Dispersive: the lanes refract each in its own direction, as one packet. */
                    refl->depth = ++b->depth;
                    uint next_branch = 0;
                    split_to_packet(b, &it, &s, true, min_weight, &next_branch, c, split);
                    *split_made = true;
                    return 0;
                }
#elif ST_RAY_WIDTH == 1 && defined(ST_DISPERSION_HERO)
                if (b->lane < 0 && (mat->flags & ST_MATERIAL_DISPERSIVE)) {
                    c->splits += 1;
                    keep_hero_lane(b, &it, stream_random(pattern, ST_HERO_STREAM, b->depth), c);
                }
#endif
                /* The radiance scales by (eta_i / eta_t)^2 (the camera side over the light side),
                 * in the ray's one index; under total internal reflection the reflection is all. */
                W(take_refraction)(b, &it, &s, in);
            }
            continue;
        }
#ifdef ST_HAS_POLARISER
        if (is_polariser(mat)) {
            if (deep) b->weight = r_select(b->weight, (lanes_t)(0), in);
            else W(pass_polariser)(sc, b, &s, mat, group, true, in);
            continue;
        }
#endif
        rmask_t on = m_not(ST_ALL_RAYS);
        if (!m_any(W(whitted_emission)(sc, b, &s, mat, group, in, radiance)))
            on = W(whitted_shade)(sc, b, &s, mat, group, min_weight, in, radiance, rays);
        b->weight = r_select(b->weight, (lanes_t)(0), in & m_not(on));
    }
    ++b->depth;
    b->weight = r_select((lanes_t)(0), b->weight, r_carried(b->weight) > min_weight);
    if (*reflects) {
        refl->depth = b->depth;
        refl->weight = r_select((lanes_t)(0), refl->weight, r_carried(refl->weight) > min_weight);
    }
    return W(branch_live)(b);
}
