// The scene model: what a scene file describes, validated and in SI-like units (lengths in scene
// units, angles in degrees, wavelengths in nm). Built by load_scene() (scene_loader.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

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
};

enum class Integrator { Whitted };

struct RenderSettings {
    Integrator integrator = Integrator::Whitted;
    int spp = 16;
    int max_depth = 8;        // mirror bounces after the first hit
    std::uint32_t seed = 1;
    double time_budget_s = 0;   // 0: no limit
    double target_error = 0;    // relative error to stop at; 0: none
};

enum class MaterialKind { Phong, Lambert, Mirror };

struct Material {
    std::string name;
    MaterialKind kind = MaterialKind::Lambert;
    Spectrum ka;            // phong: ambient reflectance Ka(lambda)
    Spectrum kd;            // phong: Kd(lambda); lambert and mirror: reflectance
    double ks = 0;          // phong
    double exponent = 1;    // phong
};

enum class ShapeKind { Sphere, Plane, Rectangle };

struct Shape {
    ShapeKind kind = ShapeKind::Sphere;
    int material = 0;  // index into Scene::materials
    Vec3 centre;       // sphere
    double radius = 1; // sphere
    Vec3 point;        // plane: a point on it; rectangle: a corner
    Vec3 normal;       // plane: unit normal; rectangle: unit normal (edge_u x edge_v)
    Vec3 edge_u, edge_v;  // rectangle: the two edges from the corner
};

struct PointLight {
    Vec3 position;
    Spectrum intensity;  // radiant intensity, W sr^-1 nm^-1 (the scale folded in)
};

struct Scene {
    std::string source;  // the file it came from
    Camera camera;
    Film film;
    SpectralSettings spectral;
    RenderSettings render;
    std::vector<Material> materials;
    std::vector<Shape> shapes;
    std::vector<PointLight> point_lights;
    std::optional<Spectrum> ambient;     // Ia(lambda), a uniform ambient radiance
    std::optional<Spectrum> background;  // radiance of rays that leave the scene
};

}  // namespace spectrace
