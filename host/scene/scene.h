// The scene model: what a scene file describes, validated and in SI-like units (lengths in scene
// units, angles in degrees, wavelengths in nm). Built by load_scene() (scene_loader.h).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "geometry/mesh.h"
#include "scene/environment_map.h"
#include "scene/texture.h"
#include "spectral/ior.h"
#include "spectral/spectrum.h"
#include "util/vec3.h"

namespace spectrace {

struct Camera {
    Vec3 position{0, 0, 5};
    Vec3 look_at{0, 0, 0};
    Vec3 up{0, 1, 0};
    double vertical_fov_deg = 40;
};

struct Film {
    int width = 640;
    int height = 480;
    double exposure_ev = 0;  // the image is multiplied by 2^exposure before colour conversion
};

struct SpectralSettings {
    double min_nm = 380;
    double max_nm = 780;
    int bins = 16;
    bool jitter = true;  // false: every sample takes the bin centres
    bool importance = false;  // jittered with density by the emitters' spectra (WavelengthLanes)
};

enum class Integrator { Whitted, Path, Light, Hybrid, Sppm };

// Whether the integrator shares path space between a path part and a light part (kernel_plan.h):
// hybrid, and sppm (hybrid with merging in place of the light part's camera links).
inline bool splits_path_space(Integrator i) { return i == Integrator::Hybrid || i == Integrator::Sppm; }

// What a shared branch's lanes do at a dispersive interface: go on together as a packet of
// single-wavelength rays (every lane kept), or, as the measured baseline, keep one lane chosen
// uniformly, weighted by the lanes it stands for (hero wavelength, pbrt-v4's TerminateSecondary).
enum class DispersionMode { Packets, Hero };

// Whether the kernels track polarisation (kernels/polarisation.cl): where the scene needs it
// (polarisation_reason, host/render/features.h), always, or never (the unpolarised approximation).
enum class PolarisationMode { Auto, On, Off };

struct RenderSettings {
    Integrator integrator = Integrator::Whitted;
    int spp = 16;
    // Bounce limits (docs/scene-format.md): a path makes at most max_depth interactions of any
    // kind (reflections, refractions, scattering, passing straight through a sheet), at most
    // max_diffuse_depth of them scattering at non-specular surfaces; light that needs more is not
    // counted. Long specular chains (total internal reflection in a fibre) want a large max_depth,
    // and a small max_diffuse_depth keeps their cost bounded.
    int max_depth = 8;
    int max_diffuse_depth = 8;  // the scene's max_depth unless given
    std::uint32_t seed = 1;
    double time_budget_s = 0;   // 0: no limit
    double target_error = 0;    // relative error to stop at; 0: none
    double min_branch_weight = 1e-4;  // whitted: dielectric branches fainter than this are not traced
    DispersionMode dispersion = DispersionMode::Packets;
    PolarisationMode polarisation = PolarisationMode::Auto;
    // The camera measures the Stokes vector, S0..S3 per bin (--polarised, for a polarised
    // spectral EXR): a render's choice, not a scene key. Needs polarisation.
    bool polarised_output = false;
    // The light tracer's particles per pass, per pixel of the film (light and hybrid). Below 1,
    // hybrid spends less of each pass on its light part: worth it where that part's light covers a
    // small share of the frame (a spectrum on a screen) and the path part carries the rest.
    double light_paths_per_pixel = 1;
    // Hybrid's photon merging (kernels/photon_grid.cl): on where the light part owns light and the
    // camera can see a scattering surface through a mirror or glass ("merging": "off" leaves that
    // light, L S+ ... D S+ E, out). Its gathering radius starts at merge_radius pixels' footprint and
    // shrinks pass by pass (render/merge_radius.h).
    bool photon_merging = true;
    double merge_radius_pixels = 2;
};

// The names of the scene keys' values ("whitted", "packets", ...); nullopt for an unknown name.
std::optional<Integrator> integrator_named(const std::string& name);
std::optional<DispersionMode> dispersion_mode_named(const std::string& name);

// An optical medium: a refractive index relative to air and an optional attenuation.
struct Medium {
    std::string name;
    IorModel ior;
    std::optional<Spectrum> attenuation;  // per metre (Beer-Lambert), converted by metres_per_unit
};

// Materials: one type per kind (docs/scene-format.md has the scene keys of each).

// The lecture's Phong model (eq. 11), for the whitted integrator only.
struct PhongMaterial {
    SurfaceSpectrum ka{Spectrum::constant(0)};  // ambient reflectance
    SurfaceSpectrum kd{Spectrum::constant(0.5)};
    double ks = 0, exponent = 1;
};

struct LambertMaterial {
    SurfaceSpectrum reflectance{Spectrum::constant(0.5)};
    std::optional<Spectrum> emission;  // emitted radiance: a glowing diffuse surface
};

// A thin film on a dielectric or a conductor (a coating, a soap film): its index (real: the film
// absorbs nothing) and its thickness in nm, linear in world height y from (y0, nm0) to (y1, nm1)
// and held beyond (equal thicknesses: a uniform film).
struct Coating {
    IorModel ior;
    double y0 = 0, nm0 = 0, y1 = 1, nm1 = 0;
};

// A smooth metal (the scene type "conductor"): a mirror whose reflectance is exact Fresnel of its
// complex index eta + i k at each angle and wavelength, relative to the medium outside it.
struct Conductor {
    Spectrum eta, k;      // relative to air (the metal catalogue's are, metals.h)
    int outside = -1;     // index into Scene::media
    std::optional<Coating> coating;
};

// A perfect mirror of the given reflectance, or a conductor (then `reflectance` is its
// reflectance at normal incidence in air, which the albedo image shows).
struct MirrorMaterial {
    SurfaceSpectrum reflectance{Spectrum::constant(1)};
    std::optional<Conductor> conductor;
};

// A Lambertian base and a normalised modified Phong lobe (kernels/bsdf.cl) of weight `lobe`,
// about the mirror direction (glossy) or back towards the source (retroreflective).
struct LobeMaterial {
    SurfaceSpectrum diffuse{Spectrum::constant(0)};
    double lobe = 0;
    double exponent = 1;
};
struct GlossyMaterial : LobeMaterial {};
struct RetroreflectiveMaterial : LobeMaterial {};

// A thin two-sided sheet (the scene types diffuse_transmission and mixed_transmission): diffuse
// reflection and transmission, and for mixed transmission a specular part straight through.
struct ThinSheetMaterial {
    SurfaceSpectrum reflectance{Spectrum::constant(0)};
    SurfaceSpectrum diffuse_transmittance{Spectrum::constant(0.5)};
    std::optional<SurfaceSpectrum> specular_transmittance;  // mixed transmission only
};

struct EmissiveMaterial {
    Spectrum radiance;
    // The emission cone about the normal: full radiance within cos_inner, smooth to zero at
    // cos_outer; -2 for both: no cone.
    double cos_outer = -2, cos_inner = -2;
};

struct CheckerMaterial {
    Spectrum even, odd;  // Lambert reflectances of the two cell colours
    double cell_size = 1;
};

struct DielectricMaterial {
    int inside = -1, outside = -1;  // indices into Scene::media
    std::optional<Coating> coating;  // on the face towards `outside`
};

// A linear polariser sheet, passed straight through: intensity transmittance `transmittance` (k1)
// for light polarised along `axis` (a unit world vector; a ray sees its part across the ray) and
// `blocked` (k2 <= k1) across it. An ideal sheet: 1 and 0 (unpolarised light: half passes).
struct PolariserMaterial {
    Spectrum transmittance = Spectrum::constant(1);
    Spectrum blocked = Spectrum::constant(0);
    Vec3 axis{1, 0, 0};
};

using MaterialModel = std::variant<PhongMaterial, LambertMaterial, MirrorMaterial, GlossyMaterial, RetroreflectiveMaterial,
                                   ThinSheetMaterial, EmissiveMaterial, CheckerMaterial, DielectricMaterial, PolariserMaterial>;

struct Material {
    std::string name;
    MaterialModel model;

    template <typename T>
    bool is() const { return std::holds_alternative<T>(model); }
    template <typename T>
    const T* as() const { return std::get_if<T>(&model); }
    template <typename T>
    T* as() { return std::get_if<T>(&model); }
    // The radiance it emits (emissive, or lambert with emission), or null.
    const Spectrum* emission() const {
        if (const auto* e = as<EmissiveMaterial>()) return &e->radiance;
        if (const auto* l = as<LambertMaterial>(); l && l->emission) return &*l->emission;
        return nullptr;
    }
};

// Whether any of a material's reflectances or transmittances is an image texture.
inline bool uses_texture(const Material& m) {
    if (const auto* p = m.as<PhongMaterial>()) return p->ka.textured() || p->kd.textured();
    if (const auto* l = m.as<LambertMaterial>()) return l->reflectance.textured();
    if (const auto* r = m.as<MirrorMaterial>()) return r->reflectance.textured();
    if (const auto* g = m.as<GlossyMaterial>()) return g->diffuse.textured();
    if (const auto* g = m.as<RetroreflectiveMaterial>()) return g->diffuse.textured();
    if (const auto* t = m.as<ThinSheetMaterial>())
        return t->reflectance.textured() || t->diffuse_transmittance.textured() ||
               (t->specular_transmittance && t->specular_transmittance->textured());
    return false;
}

enum class ShapeKind { Sphere, Plane, Rectangle, Convex, Mesh };

struct Shape {
    ShapeKind kind = ShapeKind::Sphere;
    int material = 0;  // index into Scene::materials
    Vec3 centre;       // sphere
    double radius = 1; // sphere
    Vec3 point;        // plane: a point on it; rectangle: a corner
    Vec3 normal;       // plane: unit normal; rectangle: unit normal (edge_u x edge_v)
    Vec3 edge_u, edge_v;  // rectangle: the two edges from the corner
    ConvexPolyhedron convex;  // prism, box (world space)
    TriangleMesh mesh;        // mesh (world space)
};

struct PointLight {
    Vec3 position;
    Spectrum intensity;  // radiant intensity, W sr^-1 nm^-1 (the scale folded in)
    // A spot light: full intensity within cos_inner of the axis, smooth to zero at cos_outer.
    Vec3 direction{0, 0, -1};
    double cos_outer = -2, cos_inner = -2;  // -2: no cone (a point light)
};

// A collimated beam (sunlight through a slit, a laser): a disk that emits along one direction.
struct BeamLight {
    Vec3 center;
    Vec3 direction;  // unit
    double radius = 0.01;  // a disk's; 0 for a slit
    // A slit: a rectangular cross-section `slit_width` across and `slit_length` along
    // `slit_axis` (unit, perpendicular to direction).
    double slit_width = 0, slit_length = 0;
    Vec3 slit_axis;
    double area() const { return radius > 0 ? 3.14159265358979323846 * radius * radius : slit_width * slit_length; }
    Spectrum irradiance;  // W m^-2 nm^-1 across the beam (the scale folded in)
    // Its polarisation: the Stokes vector divided by S0, in the frame whose first axis is
    // beam_polarisation_frame(direction) (unpolarised: zero).
    std::array<double, 3> stokes{0, 0, 0};
};

// The frame of a beam's Stokes vector: its first axis horizontal, up x direction (up = +y, or +z
// for a beam along y), so that its second, direction x first, is the projection of up.
Vec3 beam_polarisation_frame(const Vec3& direction);

struct Scene {
    std::string source;  // the file it came from
    // A checksum of the scene file's bytes and of every OBJ file it names, as they were read: what a
    // shard's film digest covers (a file edited during a render cannot pass for the one rendered).
    std::string input_digest;
    double metres_per_unit = 1;  // converts attenuation per metre into per scene unit
    std::vector<Medium> media;   // [0] is air, [1] vacuum, then the scene's own
    int scene_medium = 0;        // the medium around everything (the camera's)
    Camera camera;
    Film film;
    SpectralSettings spectral;
    RenderSettings render;
    std::vector<Material> materials;
    std::vector<Shape> shapes;
    std::vector<PointLight> point_lights;
    std::vector<BeamLight> beam_lights;
    std::optional<Spectrum> ambient;     // Ia(lambda), a uniform ambient radiance
    std::optional<Spectrum> background;  // radiance of rays that leave the scene (a map's: its mean)
    std::optional<EnvironmentMap> environment;  // the background as an image (environment_map.h)
    std::vector<Texture> textures;       // images on surfaces, named by SurfaceSpectrum::texture
    std::vector<std::string> warnings;   // found on load: what renders but not as the user may expect
};

}  // namespace spectrace
