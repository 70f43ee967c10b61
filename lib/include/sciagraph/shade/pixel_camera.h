// shade/pixel_camera.h — the exact camera (view/camera.h) in doubles, for the stages that shoot or
// shade through pixels (the raster back end, the ray tracer): pixel point (px, py) → its line of
// sight o + t·d (Camera::line_of_sight's formula, linear in px and py), and a 3D point → its pixel
// point. Pixel (i, j) spans [i, i+1] × [j, j+1] of Camera::to_pixel; its centre is (i + ½, j + ½).
// `scale` > 1: a finer pixel grid (supersampling), scale pixels per camera pixel.
// Built from exact numbers once, in the calling thread; then only doubles (thread-safe reads).
#pragma once

#include <Eigen/Core>

#include <array>

namespace sciagraph {
struct Camera;
}

namespace sciagraph::shade {

struct PixelCamera {
  using Vec3 = Eigen::Vector3d;
  bool perspective = true;
  Vec3 eye{0, 0, 0}, dir{0, 0, 1};  ///< eye (perspective), viewing direction (parallel)
  /// perspective: d = base + px·ex + py·ey; parallel: o = base + px·ex + py·ey
  Vec3 base{0, 0, 0}, ex{0, 0, 0}, ey{0, 0, 0};
  Vec3 f{0, 0, 1}, r{1, 0, 0}, u{0, 1, 0};  ///< the camera's forward, right, up (not unit)
  Vec3 axis_r{0, 0, 0}, axis_u{0, 0, 0};    ///< parallel: image x = axis_r·X, y = axis_u·X
  double xmax = 1, ymax = 1, cx = 0, cy = 0;
  int width = 1, height = 1;  ///< the camera's pixels
  double scale = 1;           ///< pixels per camera pixel

  PixelCamera() = default;
  PixelCamera(const Camera& c, double scale);

  /// Origin and direction (not unit) of the line of sight through pixel point (px, py).
  void ray(double px, double py, Vec3& o, Vec3& d) const {
    if (perspective) {
      o = eye;
      d = base + px * ex + py * ey;
    } else {
      o = base + px * ex + py * ey;
      d = dir;
    }
  }
  /// Pixel point of a 3D point (perspective: in front of the eye).
  std::array<double, 2> pixel(const Vec3& X) const {
    double x, y;
    if (perspective) {
      const Vec3 v = X - eye;
      const double w = v.dot(f);
      x = v.dot(r) / w;
      y = v.dot(u) / w;
    } else {
      x = axis_r.dot(X);
      y = axis_u.dot(X);
    }
    return {((x - cx) / xmax + 1) * 0.5 * width * scale, (1 - (y - cy) / ymax) * 0.5 * height * scale};
  }
};

}  // namespace sciagraph::shade
