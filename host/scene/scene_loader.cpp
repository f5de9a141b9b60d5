#include "scene/scene_loader.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <sstream>

#include <fmt/format.h>

#include "scene/environment_reader.h"
#include "scene/geometry_checks.h"
#include "scene/json_reader.h"
#include "scene/medium_reader.h"
#include "scene/polarisation_reader.h"
#include "scene/shape_reader.h"
#include "scene/spectrum_reader.h"
#include "scene/texture_reader.h"
#include "spectral/cie.h"
#include "spectral/metals.h"
#include "util/checksum.h"
#include "util/input_file.h"

namespace spectrace {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

void read_camera(const JsonReader& r, Camera& c) {
    r.expect_object({"position", "look_at", "up", "fov"});
    c.position = r.at("position").vec3();
    c.look_at = r.at("look_at").vec3();
    if (auto up = r.find("up")) c.up = up->direction();
    if (auto fov = r.find("fov")) c.vertical_fov_deg = fov->number_in(0, 180, true, true);
    if (!(length(c.look_at - c.position) > 0)) r.at("look_at").fail("a point other than the camera position");
    if (!(length(cross(c.look_at - c.position, c.up)) > 1e-12 * length(c.look_at - c.position) * length(c.up)))
        (r.has("up") ? r.at("up") : r).fail("an up vector not parallel to the view direction");
}

void read_film(const JsonReader& r, Film& f) {
    r.expect_object({"width", "height", "exposure"});
    f.width = r.integer_or("width", f.width, 1, 16384);
    f.height = r.integer_or("height", f.height, 1, 16384);
    f.exposure_ev = r.number_or("exposure", f.exposure_ev, -64, 64);
}

void read_spectral(const JsonReader& r, SpectralSettings& s) {
    r.expect_object({"range", "bins", "sampling"});
    if (auto range = r.find("range")) {
        if (range->array_size() != 2) range->fail("[min_nm, max_nm]");
        s.min_nm = range->at(std::size_t{0}).number_in(cie::kTableMinNm, cie::kTableMaxNm);
        s.max_nm = range->at(std::size_t{1}).number_in(cie::kTableMinNm, cie::kTableMaxNm);
        if (!(s.max_nm > s.min_nm)) range->at(std::size_t{1}).fail(fmt::format("a wavelength above {} nm", s.min_nm));
    }
    s.bins = r.integer_or("bins", s.bins, 1, 1024);
    if (auto m = r.find("sampling")) {
        const std::string v = m->string();
        s.jitter = v != "centres" && v != "centers";
        s.importance = v == "importance";
        if (v != "jittered" && v != "importance" && s.jitter) m->fail("\"jittered\", \"importance\" or \"centres\"");
    }
}

void read_render(const JsonReader& r, RenderSettings& s) {
    r.expect_object({"integrator", "spp", "max_depth", "max_diffuse_depth", "seed", "time_budget", "target_error",
                     "min_branch_weight", "dispersion", "light_paths", "polarisation", "merging", "merge_radius"});
    if (auto i = r.find("integrator")) {
        const auto kind = integrator_named(i->string());
        if (!kind) i->fail("\"whitted\", \"path\", \"light\", \"hybrid\" or \"sppm\"");
        s.integrator = *kind;
    }
    if (auto d = r.find("dispersion")) {
        const auto mode = dispersion_mode_named(d->string());
        if (!mode) d->fail("\"packets\" or \"hero\"");
        s.dispersion = *mode;
    }
    if (auto p = r.find("polarisation")) s.polarisation = read_polarisation_mode(*p);
    s.spp = r.integer_or("spp", s.spp, 1, 1 << 20);
    s.max_depth = r.integer_or("max_depth", s.max_depth, 0, 1 << 20);
    s.max_diffuse_depth = r.integer_or("max_diffuse_depth", s.max_depth, 0, 1 << 20);
    s.seed = static_cast<std::uint32_t>(r.integer_or("seed", static_cast<int>(s.seed), 0, 2147483647));
    s.time_budget_s = r.number_or("time_budget", s.time_budget_s, 0, kInf);
    s.target_error = r.number_or("target_error", s.target_error, 0, 1);
    s.min_branch_weight = r.number_or("min_branch_weight", s.min_branch_weight, 0, 1);
    if (auto l = r.find("light_paths")) s.light_paths_per_pixel = l->number_in(0, 1, true);
    if (auto m = r.find("merging")) {
        const std::string v = m->string();
        if (v != "auto" && v != "off") m->fail("\"auto\" or \"off\"");
        s.photon_merging = v == "auto";
    }
    s.merge_radius_pixels = r.number_or("merge_radius", s.merge_radius_pixels, 0.25, 64);
}

// The keys "angle" (outer half-angle) and "inner_angle" (where the falloff starts; default: angle,
// a hard edge) of r, in degrees, as cosines.
void read_cone_angles(const JsonReader& r, double& cos_outer, double& cos_inner) {
    const double outer = r.at("angle").number_in(0, 180, true);
    const double inner = r.number_or("inner_angle", outer, 0, outer);
    cos_outer = std::cos(outer * M_PI / 180);
    cos_inner = std::cos(inner * M_PI / 180);
}

// Energy conservation: what a material reflects and transmits, total(nm), is at most 1 at every
// wavelength of the scene's range; the error names the last of `keys` the material has.
void check_energy(const JsonReader& r, const Scene& scene, std::initializer_list<const char*> keys,
                  const std::function<double(double)>& total) {
    for (double nm = scene.spectral.min_nm; nm <= scene.spectral.max_nm; nm += 1.0) {
        const double t = total(nm);
        if (t <= 1.0 + 1e-12) continue;
        std::string named, last;
        for (const char* k : keys)
            if (r.has(k)) {
                named += (named.empty() ? "" : " + ") + std::string(k);
                last = k;
            }
        const JsonReader where = last.empty() ? r : r.at(last);
        where.fail(fmt::format("{} <= 1 at every wavelength (energy conservation); at {} nm the sum is {:.4f}",
                               named.empty() ? "the parts' sum" : named, nm, t));
    }
}

PhongMaterial read_phong(const JsonReader& r, SurfaceSpectrumReader& surface) {
    r.expect_object({"type", "ka", "kd", "ks", "exponent"});
    PhongMaterial p;
    p.ka = surface.read_or(r, "ka", 0.0);
    p.kd = surface.read_or(r, "kd", 0.5);
    p.ks = r.number_or("ks", 0.0, 0, 1);
    p.exponent = r.number_or("exponent", 1.0, 0, 1e7);
    return p;
}

LambertMaterial read_lambert(const JsonReader& r, SurfaceSpectrumReader& surface) {
    r.expect_object({"type", "reflectance", "emission"});
    LambertMaterial l;
    l.reflectance = surface.read_or(r, "reflectance", 0.5);
    if (auto e = r.find("emission")) l.emission = read_spectrum(*e, SpectrumRole::Emission);
    return l;
}

// glossy (a lobe about the mirror direction) or retroreflective (about the way back).
LobeMaterial read_lobe(const JsonReader& r, const Scene& scene, SurfaceSpectrumReader& surface, bool glossy) {
    const char* lobe = glossy ? "specular" : "retro";
    r.expect_object({"type", "diffuse", lobe, "exponent"});
    LobeMaterial g;
    g.diffuse = surface.read_or(r, "diffuse", 0.0);
    g.lobe = r.number_or(lobe, glossy ? 0.5 : 0.8, 0, 1);
    g.exponent = r.number_or("exponent", glossy ? 100.0 : 30.0, 0, 1e7);
    check_energy(r, scene, {"diffuse", lobe}, [&](double nm) { return g.diffuse.spectrum.at(nm) + g.lobe; });
    return g;
}

// diffuse_transmission, or mixed_transmission (with a specular part straight through).
ThinSheetMaterial read_thin_sheet(const JsonReader& r, const Scene& scene, SurfaceSpectrumReader& surface, bool mixed) {
    const char* diffuse_t = mixed ? "diffuse_transmittance" : "transmittance";
    if (mixed) r.expect_object({"type", "reflectance", diffuse_t, "specular_transmittance"});
    else r.expect_object({"type", "reflectance", diffuse_t});
    ThinSheetMaterial t;
    t.reflectance = surface.read_or(r, "reflectance", 0.0);
    t.diffuse_transmittance = surface.read_or(r, diffuse_t, mixed ? 0.2 : 0.5);
    if (mixed) t.specular_transmittance = surface.read_or(r, "specular_transmittance", 0.5);
    // A texture counts with its largest value at each wavelength (scene/texture.h).
    check_energy(r, scene, {"reflectance", diffuse_t, "specular_transmittance"}, [&](double nm) {
        return t.reflectance.spectrum.at(nm) + t.diffuse_transmittance.spectrum.at(nm) +
               (t.specular_transmittance ? t.specular_transmittance->spectrum.at(nm) : 0.0);
    });
    return t;
}

EmissiveMaterial read_emissive(const JsonReader& r) {
    r.expect_object({"type", "radiance", "cone"});
    EmissiveMaterial e;
    e.radiance = read_spectrum(r.at("radiance"), SpectrumRole::Emission);
    if (auto cone = r.find("cone")) {
        cone->expect_object({"angle", "inner_angle"});
        read_cone_angles(*cone, e.cos_outer, e.cos_inner);
    }
    return e;
}

CheckerMaterial read_checker(const JsonReader& r) {
    r.expect_object({"type", "even", "odd", "size"});
    CheckerMaterial c;
    c.even = read_spectrum(r.at("even"), SpectrumRole::Reflectance);
    c.odd = read_spectrum(r.at("odd"), SpectrumRole::Reflectance);
    c.cell_size = r.at("size").number_in(0, kInf, true);
    return c;
}

// A thin film: {"ior": INDEX, "thickness": nm} or a thickness linear in world height,
// {"from": [y, nm], "to": [y, nm]}. Thicknesses in [0, 1e5] nm (beyond a few micrometres the
// fringes are finer than any bin and average out: the film is then just its two faces).
Coating read_coating(const JsonReader& r, const SpectralSettings& range) {
    r.expect_object({"ior", "thickness"});
    Coating c;
    c.ior = read_ior(r.at("ior"));
    if (auto p = check_ior(c.ior, range.min_nm, range.max_nm))
        r.at("ior").fail(fmt::format("a film index that is finite and >= 1 over the spectral range {}-{} nm: {}", range.min_nm,
                                     range.max_nm, p->what));
    const JsonReader t = r.at("thickness");
    if (t.value().is_number()) {
        c.nm0 = c.nm1 = t.number_in(0, 1e5);
        return c;
    }
    if (!t.value().is_object()) t.fail("a thickness in nm, or {\"from\": [y, nm], \"to\": [y, nm]} (linear in height)");
    t.expect_object({"from", "to"});
    auto point = [](const JsonReader& p, double& y, double& nm) {
        if (p.array_size() != 2) p.fail("[y, nm]: a height and the film's thickness there");
        y = p.at(std::size_t{0}).number();
        nm = p.at(std::size_t{1}).number_in(0, 1e5);
    };
    point(t.at("from"), c.y0, c.nm0);
    point(t.at("to"), c.y1, c.nm1);
    if (!(c.y1 != c.y0)) t.at("to").fail("a height other than \"from\"'s");
    return c;
}

// A dielectric's inside is a named medium or its own (appended to scene.media); its outside a
// named medium or the scene's.
DielectricMaterial read_dielectric(const JsonReader& r, const std::string& name, Scene& scene,
                                   const std::map<std::string, int>& media, std::vector<std::string>& media_paths) {
    r.expect_object({"type", "ior", "attenuation", "transmittance", "inside", "outside", "coating"});
    DielectricMaterial d;
    if (r.has("inside") == r.has("ior")) r.fail("a dielectric with either \"ior\" or \"inside\" (a medium name)");
    if (auto in = r.find("inside")) {
        if (r.has("attenuation") || r.has("transmittance"))
            r.fail("attenuation in the medium named by \"inside\", not in the material");
        d.inside = in->name_in(media, "a medium");
    } else {
        scene.media.push_back(read_medium(r, "material " + name));
        media_paths.push_back(r.path() + "/ior");
        d.inside = static_cast<int>(scene.media.size() - 1);
    }
    d.outside = r.has("outside") ? r.at("outside").name_in(media, "a medium") : scene.scene_medium;
    if (auto f = r.find("coating")) d.coating = read_coating(*f, scene.spectral);
    return d;
}

// A conductor's eta (> 0) or k (>= 0): a number or a table, finite over the spectral range.
Spectrum read_metal_coefficient(const JsonReader& r, const SpectralSettings& range, bool is_eta) {
    Spectrum s = read_spectrum_value(r, SpectrumRole::Coefficient);  // lines are refused there
    for (double nm = range.min_nm;; nm = std::min(nm + 1, range.max_nm)) {
        const double x = s.at(nm);
        if (!std::isfinite(x) || (is_eta && !(x > 0)))
            r.fail(fmt::format("{} over the spectral range {}-{} nm; it is {} at {} nm",
                               is_eta ? "a finite index above 0" : "a finite extinction coefficient >= 0", range.min_nm,
                               range.max_nm, x, nm));
        if (nm == range.max_nm) break;
    }
    return s;
}

// A conductor: a catalogue metal, or eta and k as spectra (numbers or tables); its outside a named
// medium or the scene's. eta > 0 and k >= 0, finite, over the spectral range.
MirrorMaterial read_conductor(const JsonReader& r, const Scene& scene, const std::map<std::string, int>& media) {
    r.expect_object({"type", "metal", "eta", "k", "outside", "coating"});
    Conductor c;
    if (r.has("metal") == (r.has("eta") || r.has("k")))
        r.fail("a conductor with either \"metal\" (a catalogue name) or both \"eta\" and \"k\"");
    if (auto m = r.find("metal")) {
        const auto metal = catalogue_metal(m->string());
        if (!metal) {
            std::string list;
            for (const auto& n : catalogue_metal_names()) list += (list.empty() ? "\"" : ", \"") + n + "\"";
            m->fail("a metal of the catalogue (" + list + ")");
        }
        c.eta = Spectrum(FunctionSpectrum{[metal](double nm) { return metal->n_at(nm); }, metal->name + " n"});
        c.k = Spectrum(FunctionSpectrum{[metal](double nm) { return metal->k_at(nm); }, metal->name + " k"});
    } else {
        c.eta = read_metal_coefficient(r.at("eta"), scene.spectral, true);
        c.k = read_metal_coefficient(r.at("k"), scene.spectral, false);
    }
    c.outside = r.has("outside") ? r.at("outside").name_in(media, "a medium") : scene.scene_medium;
    if (auto f = r.find("coating")) c.coating = read_coating(*f, scene.spectral);
    MirrorMaterial m;
    const IorModel outside = scene.media[static_cast<std::size_t>(c.outside)].ior;
    m.reflectance.spectrum = Spectrum(FunctionSpectrum{[eta = c.eta, k = c.k, outside](double nm) {
                                                           const double n_out = outside.at(nm);
                                                           return normal_reflectance(eta.at(nm) / n_out, k.at(nm) / n_out);
                                                       },
                                                       "conductor reflectance at normal incidence"});
    m.conductor = std::move(c);
    return m;
}

// `media` maps medium names to indices in scene.media; inline dielectric media are appended.
Material read_material(const JsonReader& r, const std::string& name, Scene& scene, SurfaceSpectrumReader& surface,
                       const std::map<std::string, int>& media, std::vector<std::string>& media_paths) {
    Material m;
    m.name = name;
    const std::string type = r.at("type").string();
    if (type == "phong") m.model = read_phong(r, surface);
    else if (type == "lambert") m.model = read_lambert(r, surface);
    else if (type == "mirror") {
        r.expect_object({"type", "reflectance"});
        m.model = MirrorMaterial{surface.read_or(r, "reflectance", 1.0), std::nullopt};
    } else if (type == "glossy") m.model = GlossyMaterial{read_lobe(r, scene, surface, true)};
    else if (type == "retroreflective") m.model = RetroreflectiveMaterial{read_lobe(r, scene, surface, false)};
    else if (type == "diffuse_transmission" || type == "mixed_transmission")
        m.model = read_thin_sheet(r, scene, surface, type == "mixed_transmission");
    else if (type == "emissive") m.model = read_emissive(r);
    else if (type == "checker") m.model = read_checker(r);
    else if (type == "dielectric") m.model = read_dielectric(r, name, scene, media, media_paths);
    else if (type == "conductor") m.model = read_conductor(r, scene, media);
    else if (type == "polariser") m.model = read_polariser(r, scene.spectral);
    else
        r.at("type").fail("\"phong\", \"lambert\", \"glossy\", \"retroreflective\", \"diffuse_transmission\", "
                          "\"mixed_transmission\", \"mirror\", \"conductor\", \"dielectric\", \"polariser\", \"emissive\" or \"checker\"");
    return m;
}

BeamLight read_beam(const JsonReader& r) {
    r.expect_object({"type", "center", "direction", "radius", "slit", "spectrum", "scale", "polarisation"});
    BeamLight b;
    b.center = r.at("center").vec3();
    b.direction = normalize(r.at("direction").direction());
    if (r.has("slit") == r.has("radius")) r.fail("either \"radius\" (a disk) or \"slit\" (a rectangle), not both or neither");
    if (r.has("radius")) {
        b.radius = r.at("radius").number_in(0, kInf, true);
    } else {
        const JsonReader s = r.at("slit");
        s.expect_object({"width", "length", "along"});
        b.radius = 0;
        b.slit_width = s.at("width").number_in(0, kInf, true);
        b.slit_length = s.at("length").number_in(0, kInf, true);
        // The slit's length axis, made perpendicular to the beam.
        const Vec3 along = s.at("along").direction();
        const Vec3 across = along - b.direction * dot(along, b.direction);
        if (length(across) < 1e-6 * length(along)) s.at("along").fail("a direction not parallel to the beam's");
        b.slit_axis = normalize(across);
    }
    const Spectrum s = read_spectrum(r.at("spectrum"), SpectrumRole::Emission);
    b.irradiance = Spectrum(s.kind(), s.scale() * r.number_or("scale", 1.0, 0, kInf));
    check_emission_range(r.at(r.has("scale") ? "scale" : "spectrum"), b.irradiance);
    if (auto p = r.find("polarisation")) b.stokes = read_beam_polarisation(*p);
    return b;
}

PointLight read_light(const JsonReader& r) {
    const std::string type = r.at("type").string();
    if (type != "point" && type != "spot") r.at("type").fail("\"point\", \"spot\" or \"beam\"");
    PointLight l;
    if (type == "spot") {
        r.expect_object({"type", "position", "direction", "angle", "inner_angle", "spectrum", "scale"});
        l.direction = normalize(r.at("direction").direction());
        read_cone_angles(r, l.cos_outer, l.cos_inner);
    } else {
        r.expect_object({"type", "position", "spectrum", "scale"});
    }
    l.position = r.at("position").vec3();
    const Spectrum s = read_spectrum(r.at("spectrum"), SpectrumRole::Emission);
    l.intensity = Spectrum(s.kind(), s.scale() * r.number_or("scale", 1.0, 0, kInf));
    check_emission_range(r.at(r.has("scale") ? "scale" : "spectrum"), l.intensity);
    return l;
}

// A textured mesh needs its texture coordinates (kernels/texture.cl).
void check_textured_meshes(const Scene& scene, const JsonReader& shapes) {
    for (std::size_t i = 0; i < scene.shapes.size(); ++i) {
        const Shape& s = scene.shapes[i];
        const Material& m = scene.materials[static_cast<std::size_t>(s.material)];
        if (s.kind == ShapeKind::Mesh && uses_texture(m) && s.mesh.uvs.empty())
            shapes.at(i).fail(fmt::format("a mesh with texture coordinates (OBJ \"vt\") for the texture of material \"{}\"", m.name));
    }
}

// Phong is the lecture's model for whitted; the sampling integrators refuse it.
void check_integrator_materials(const Scene& scene, const JsonReader& mats) {
    if (scene.render.integrator == Integrator::Whitted) return;
    for (const auto& m : scene.materials)
        if (m.is<PhongMaterial>())
            mats.at(m.name).at("type").fail("a material the path, light and hybrid integrators render (lambert, glossy, retroreflective, "
                                            "diffuse_transmission, mixed_transmission, checker, mirror, conductor, dielectric, polariser, emissive); \"phong\" is the lecture's model for the whitted integrator");
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& source, const LoadOptions& options) {
    const nlohmann::json doc = parse_json(text, source);
    const JsonReader root(doc, source);
    root.expect_object({"camera", "film", "spectral", "render", "ambient", "background", "materials", "shapes",
                        "lights", "description", "media", "medium", "metres_per_unit"});
    Scene scene;
    scene.source = source;
    read_camera(root.at("camera"), scene.camera);
    if (auto f = root.find("film")) read_film(*f, scene.film);
    if (auto s = root.find("spectral")) read_spectral(*s, scene.spectral);
    if (auto r = root.find("render")) read_render(*r, scene.render);
    if (options.integrator) scene.render.integrator = *options.integrator;
    if (auto a = root.find("ambient")) scene.ambient = read_spectrum(*a, SpectrumRole::Emission);
    const std::string folder = std::filesystem::path(source).parent_path().string();
    if (auto b = root.find("background")) {
        if (is_environment_map(*b)) {
            scene.environment = read_environment_map(*b, folder.empty() ? "." : folder, options.sandbox, options.ocio_config);
            scene.background = mean_radiance(*scene.environment);
        } else {
            scene.background = read_spectrum(*b, SpectrumRole::Emission);
        }
    }
    if (auto d = root.find("description")) d->string();

    if (auto m = root.find("metres_per_unit")) scene.metres_per_unit = m->number_in(0, kInf, true);

    // Media: the built-in air and vacuum, then the scene's own.
    std::map<std::string, int> media;
    std::vector<std::string> media_paths = {"/media/air", "/media/vacuum"};
    scene.media.push_back(Medium{"air", IorModel{}, std::nullopt});
    IorModel vacuum;
    vacuum.kind = IorModel::Kind::Vacuum;
    vacuum.name = "vacuum";
    scene.media.push_back(Medium{"vacuum", vacuum, std::nullopt});
    media["air"] = 0;
    media["vacuum"] = 1;
    if (auto ms = root.find("media")) {
        if (!ms->value().is_object()) ms->fail("an object of named media");
        for (const auto& item : ms->value().items()) {
            const JsonReader m = ms->at(item.key());
            if (media.count(item.key())) m.fail("a medium name other than the built-in \"air\" and \"vacuum\"");
            m.expect_object({"ior", "attenuation", "transmittance"});
            media[item.key()] = static_cast<int>(scene.media.size());
            scene.media.push_back(read_medium(m, item.key()));
            media_paths.push_back(m.path() + "/ior");
        }
    }
    if (auto m = root.find("medium")) {
        scene.scene_medium = m->name_in(media, "a medium");
    }

    std::map<std::string, int> material_index;
    const JsonReader mats = root.at("materials");
    if (!mats.value().is_object()) mats.fail("an object of named materials");
    SurfaceSpectrumReader surface(scene, folder.empty() ? "." : folder, options.sandbox, options.ocio_config);
    for (const auto& item : mats.value().items()) {
        const JsonReader m = mats.at(item.key());
        material_index[item.key()] = static_cast<int>(scene.materials.size());
        scene.materials.push_back(read_material(m, item.key(), scene, surface, media, media_paths));
    }
    validate_media(scene, media_paths);

    const JsonReader shapes = root.at("shapes");
    for (std::size_t i = 0; i < shapes.array_size(); ++i)
        scene.shapes.push_back(read_shape(shapes.at(i), material_index, folder.empty() ? "." : folder, options.sandbox));
    check_geometry(scene, shapes);
    check_textured_meshes(scene, shapes);
    if (auto lights = root.find("lights"))
        for (std::size_t i = 0; i < lights->array_size(); ++i) {
            const JsonReader l = lights->at(i);
            if (l.at("type").string() == "beam") scene.beam_lights.push_back(read_beam(l));
            else scene.point_lights.push_back(read_light(l));
        }
    check_integrator_materials(scene, mats);
    check_polarisation_off(scene, root);
    return scene;
}

Scene with_fixed_sampling(Scene scene, int width, int height, int spp) {
    scene.film.width = width;
    scene.film.height = height;
    scene.render.spp = spp;
    scene.render.time_budget_s = 0;
    scene.render.target_error = 0;
    return scene;
}

Scene load_scene(const std::string& path, const LoadOptions& options) {
    const std::string text = read_input_file(path, "scene file", kMaxSceneBytes, path + ": /: ");
    Scene scene = parse_scene(text, path, options);
    std::string files;  // the meshes, map and textures it reads
    for (const Shape& s : scene.shapes)
        if (!s.mesh.file_digest.empty()) files += s.mesh.file_digest + "\n";
    if (scene.environment) files += scene.environment->file_digest + "\n";
    for (const Texture& t : scene.textures) files += t.image->file_digest + "\n";
    scene.input_digest = checksum64_hex({text, files});
    return scene;
}

std::optional<Integrator> integrator_named(const std::string& name) {
    if (name == "whitted") return Integrator::Whitted;
    if (name == "path") return Integrator::Path;
    if (name == "light") return Integrator::Light;
    if (name == "hybrid") return Integrator::Hybrid;
    if (name == "sppm") return Integrator::Sppm;
    return std::nullopt;
}

std::optional<DispersionMode> dispersion_mode_named(const std::string& name) {
    if (name == "packets") return DispersionMode::Packets;
    if (name == "hero") return DispersionMode::Hero;
    return std::nullopt;
}

}  // namespace spectrace
