// The camera's orthonormal frame and the half-extents of its image plane at distance 1: what the
// kernels' camera rays are made from (render/packed_scene.cpp) and what the view frustum is
// (scene/shape_bounds.cpp, camera_may_see).
#pragma once

#include <cmath>

#include "scene/scene.h"

namespace spectrace {

struct CameraFrame {
    Vec3 forward, right, up;
    double half_width = 0, half_height = 0;  // tan of the half field of view, across and up
};

inline CameraFrame camera_frame(const Scene& scene) {
    const Camera& c = scene.camera;
    CameraFrame f;
    f.forward = normalize(c.look_at - c.position);
    f.right = normalize(cross(f.forward, c.up));
    f.up = cross(f.right, f.forward);
    f.half_height = std::tan(c.vertical_fov_deg * M_PI / 360.0);
    f.half_width = f.half_height * scene.film.width / scene.film.height;
    return f;
}

}  // namespace spectrace
