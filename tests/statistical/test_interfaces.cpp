// Conductors and thin films in the path tracer, which picks one way at each interface (for a
// film, by the lanes' mean reflectance), against whitted, which follows every branch exactly.
#include <gtest/gtest.h>

#include "render/renderer.h"
#include "test_support.h"

using namespace spectrace;

TEST(Interfaces, PathAgreesWithWhittedThroughFilmsAndOffMetals) {
    // Only specular chains: a soap bubble (a water film draining with height), a coated flint
    // sphere (dispersive: its lanes split into packets) and a coated gold sphere, under a sky and a
    // softbox; every path ends in the sky or the box, so both integrators estimate one image.
    const Scene s = support::scene_from_json(R"({
      "camera": {"position": [0, 0.2, 4], "look_at": [0, 0, 0], "fov": 40},
      "film": {"width": 36, "height": 24},
      "spectral": {"range": [400, 700], "bins": 16},
      "render": {"spp": 16, "max_depth": 8, "min_branch_weight": 1e-7},
      "background": {"illuminant": "D65", "scale": 0.5},
      "materials": {
        "soap": {"type": "dielectric", "ior": 1, "coating": {"ior": {"catalogue": "water"}, "thickness": {"from": [-0.6, 900], "to": [0.6, 80]}}},
        "coated-flint": {"type": "dielectric", "ior": {"catalogue": "N-SF11"}, "coating": {"ior": 1.38, "thickness": 300}},
        "coated-gold": {"type": "conductor", "metal": "Au", "coating": {"ior": 1.5, "thickness": 250}},
        "box": {"type": "emissive", "radiance": {"blackbody": 5000, "scale": 3}}},
      "shapes": [{"type": "sphere", "center": [-1.3, 0, 0], "radius": 0.6, "material": "soap"},
                 {"type": "sphere", "center": [0, 0, 0], "radius": 0.6, "material": "coated-flint"},
                 {"type": "sphere", "center": [1.3, 0, 0], "radius": 0.6, "material": "coated-gold"},
                 {"type": "rectangle", "corner": [-2, 1.5, 5], "edge_u": [4, 0, 0], "edge_v": [0, 1.5, 0], "material": "box"}]})");
    const auto path = support::over_seeds(s, Integrator::Path);
    const auto whitted = support::over_seeds(s, Integrator::Whitted);
    EXPECT_TRUE(support::same_image(path, whitted));
}
