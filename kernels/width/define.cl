/* The names of one ray width (kernels/ray_width.cl): include with ST_RAY_WIDTH 1 or 16 defined,
 * before a width/ layer, and width/undef.cl after it. No include guard: it is included once per
 * width. At width 1 every operation expands to the expression the one-ray code always had. */
#if ST_RAY_WIDTH == 1
#define W(name) name              /* a width's name for a function or type */
#define rreal_t real                /* one value per ray */
#define rint_t int
#define ruint_t uint
#define rmask_t int                 /* what comparisons of rreal_t and rint_t return: 0 or 1 */
#define rvec3_t real3
#define RVEC3(v) (v)              /* a real3 given to every ray */
#define V3(x, y, z) ((real3)(x, y, z))
#define v3_add(a, b) ((a) + (b))
#define v3_sub(a, b) ((a) - (b))
#define v3_scale(a, s) ((a) * (s))
#define v3_neg(a) (-(a))
#define v3_dot(a, b) dot(a, b)
#define v3_dotr(a, b) dot(a, b)   /* with a real3 */
#define v3_normalize(a) normalize(a)
#define v3_length(a) length(a)
#define v3_div(a, s) ((a) / (s))
#define v3_select(a, b, m) ((m) ? (b) : (a))
#define r_select(a, b, m) ((m) ? (b) : (a))
#define i_select(a, b, m) ((m) ? (b) : (a))
#define m_any(m) (m)
#define m_all(m) (m)
#define m_all_rarely(m) (m)
#define m_not(m) (!(m))
#define m_int(m) (m)              /* a mask from a comparison of rint_t, for rreal_t selects */
#define r_min(v) (v)              /* the smallest over the rays */
#define ST_ALL_RAYS 1
#define r_carried(w) max_lane(w)  /* the largest weight the ray carries: all its wavelengths */
#define r_own(v, lane) lane_of(v, (lane) >= 0 ? (uint)(lane) : 0u) /* a spectrum's value for the ray's index */
/* A probability for choosing between two ways that weigh every lane (a film's reflectance): the
 * ray's own lane's, or for a shared ray the lanes' mean, so that no lane's weight F / p grows large. */
#define r_choice(v, lane) ((lane) >= 0 ? lane_of(v, (uint)(lane)) : mean_lane(v))
#define r_hash_combine hash_combine
#define r_unit(x) u32_to_unit(x)
#define r_count(m) ((m) ? 1u : 0u)
#define r_to_int(x) ((int)(x))
/* Spectrum rows (one per ray) at lane group `group`: every wavelength of the ray's row. */
#define r_spectrum(sc, rows, group, mask) spectrum_lanes((sc)->spectra, (sc)->lanes, rows, group)
/* The one-ray forms of a packet's gathers: "for each ray in mask" runs its body once per ray,
 * where ST_RAY_ reads that ray's value of a per-ray variable and ST_PUT_ writes it (a packet runs
 * the body per lane l; nothing else in the widths differs by lane). */
/* acc += w x where mask holds; the one-ray form keeps the product last, as the fused
 * multiply-add of the plain expression (a select in between would round differently). */
#define ST_ADD_WHERE(acc, mask, w, x) \
    if (mask) (acc) += (w) * (x)
#define ST_EACH_RAY(mask) if (mask)
#define ST_RAY_INT(v) (v)
#define ST_RAY_MASK(m) (m)
#define ST_RAY_REAL(v) (v)
#define ST_RAY_VEC3(v) (v)
#define ST_PUT_REAL(dst, x) ((dst) = (x))
#define ST_PUT_INT(dst, x) ((dst) = (x))
#define ST_PUT_VEC3(dst, x) ((dst) = (x))
/* The ray ST_EACH_RAY's body is at, for a function called from it, and writing that ray's value. */
#define ST_LANE 0u
#define ST_PUT_REAL_AT(dst, lane, x) ((void)(lane), (dst) = (x))
#elif ST_RAY_WIDTH == 16
#define W(name) name##_x16
#define rreal_t lanes_t
#define rint_t lint_t
#define ruint_t uint16
#define rmask_t lmask_t
#define rvec3_t lanes3
#define RVEC3(v) lanes3_of(v)
#define V3(x, y, z) make3(x, y, z)
#define v3_add add3
#define v3_sub sub3
#define v3_scale scale3
#define v3_neg neg3
#define v3_dot dot3
#define v3_dotr dot3r
#define v3_normalize normalize3
#define v3_length(a) sqrt(dot3(a, a))
#define v3_div(a, s) scale3(a, REAL(1.0) / (s))
#define v3_select select3
#define r_select(a, b, m) select(a, b, m)
#define i_select(a, b, m) select(a, b, ST_IMASK(m))
#define m_any(m) any_set(m)
#define m_all(m) all_set(m)
/* m_all where the answer is nearly always no: ray 0's lane first, which settles most packets without
 * the reduction. In a convex shape's loop over its planes the reduction had made prism-view's
 * intersect_convex_x16 1.4x dearer than PoCL's lane-by-lane all() (docs/performance.md, sixth set). */
#define m_all_rarely(m) ((m).s0 < 0 && all_set(m))
#define m_not(m) (~(m))
#define m_int(m) ST_LMASK(m)
#define r_min(v) (-max_lane(-(v)))
#define ST_ALL_RAYS ((lmask_t)(-1))
#define r_carried(w) (w) /* ray l carries lane l alone */
#define r_own(v, lane) (v)
#define r_choice(v, lane) (v)
#define r_hash_combine hash_combine_lanes
#define r_unit(x) (convert_lanes((x) >> 8) * REAL(5.9604644775390625e-8))
#define r_count(m) popcount_lanes(m)
#define r_to_int(x) convert_int16(x)
/* Ray l's wavelength of its row: lane l of row rows[l] (for the rays in mask; 0 elsewhere). */
#define r_spectrum(sc, rows, group, mask) spectrum_gather((sc)->spectra, (sc)->lanes, rows, group, mask)
#define ST_ADD_WHERE(acc, mask, w, x) ((acc) += select((lanes_t)(0), (w) * (x), mask))
#define ST_EACH_RAY(mask) for (uint bits_ = lane_bits(mask), l_ = 0; bits_ != 0 && ((l_ = next_lane(&bits_)), 1);)
#define ST_RAY_INT(v) lint_of(v, l_)
#define ST_RAY_MASK(m) mask_of(m, l_)
#define ST_RAY_REAL(v) lane_of(v, l_)
#define ST_RAY_VEC3(v) lane3_of(v, l_)
#define ST_PUT_REAL(dst, x) set_lane(&(dst), l_, x)
#define ST_PUT_INT(dst, x) set_lint(&(dst), l_, x)
#define ST_PUT_VEC3(dst, x) set_lane3(&(dst), l_, x)
#define ST_LANE l_
#define ST_PUT_REAL_AT(dst, lane, x) set_lane(&(dst), lane, x)
#else
#error "ST_RAY_WIDTH must be 1 or 16"
#endif
