// Helpers of the view tests: camera specs and exact sample points of a camera's window.
#pragma once

#include "sciagraph/core/generate.h"
#include "sciagraph/view/camera.h"

#include <random>
#include <vector>

namespace sciagraph::test {

inline CameraSpec perspective(Vec3d eye, Vec3d target, double fov = 50, Vec3d up = {0, 0, 1}) {
  CameraSpec c;
  c.type = CameraSpec::Type::Perspective;
  c.eye = eye;
  c.target = target;
  c.up = up;
  c.fov_deg = fov;
  c.width = 400;
  c.height = 300;
  return c;
}

inline CameraSpec parallel(Vec3d dir, Vec3d up = {0, 0, 1}) {
  CameraSpec c;
  c.type = CameraSpec::Type::Parallel;
  c.direction = dir;
  c.up = up;
  c.width = 400;
  c.height = 300;
  return c;
}

/// Random rational points inside the window.
inline std::vector<Point2> sample_window(const Camera& cam, int n, std::mt19937& rng) {
  std::uniform_int_distribution<int> w(-999983, 999983);
  std::vector<Point2> out;
  for (int k = 0; k < n; ++k)
    out.emplace_back(cam.window_centre.x() + cam.x_max * FT(w(rng)) / 1000003,
                     cam.window_centre.y() + cam.y_max * FT(w(rng)) / 1000003);
  return out;
}

/// The lecture's kind of scene: a ground, three boxes (C without a bottom), a sun and a point light.
inline Scene lecture_like() {
  Scene s;
  add_mesh(s, make_quad(-6, -6, 14, 10, 0, false, "ground"));
  add_mesh(s, make_box(0, 0, 0, 2, 2, 4, true, "A"));
  add_mesh(s, make_box(3, 0, 0, 6, 2, 2, true, "B"));
  add_mesh(s, make_box(-3, 4, 0, 1, 5, 3, false, "C"));
  s.lights.push_back(sun_from_direction({-1, -0.5, 1}));
  s.lights.push_back(point_light({1, -3, 5}));
  return s;
}

}  // namespace sciagraph::test
