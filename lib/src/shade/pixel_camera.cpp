// The exact camera in doubles (shade/pixel_camera.h).
#include "sciagraph/shade/pixel_camera.h"

#include "sciagraph/view/camera.h"

namespace sciagraph::shade {

namespace {
PixelCamera::Vec3 to_vec(const Point3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
PixelCamera::Vec3 to_vec(const Vector3& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}
}  // namespace

PixelCamera::PixelCamera(const Camera& c, double s) : scale(s) {
  perspective = c.type == CameraSpec::Type::Perspective;
  f = to_vec(c.forward);
  r = to_vec(c.right);
  u = to_vec(c.up);
  eye = perspective ? to_vec(c.eye) : Vec3(0, 0, 0);
  dir = perspective ? f : to_vec(c.direction);
  xmax = CGAL::to_double(c.x_max);
  ymax = CGAL::to_double(c.y_max);
  cx = CGAL::to_double(c.window_centre.x());
  cy = CGAL::to_double(c.window_centre.y());
  width = c.width;
  height = c.height;
  // Image x = (2 px / (W s) − 1) xmax + cx, y = (1 − 2 py / (H s)) ymax + cy.
  const double ax = 2 * xmax / (width * s), bx = cx - xmax;
  const double ay = -2 * ymax / (height * s), by = cy + ymax;
  const Vec3 rr = r / r.squaredNorm(), uu = u / u.squaredNorm();
  ex = ax * rr;
  ey = ay * uu;
  base = bx * rr + by * uu;
  if (perspective) {
    base += f / f.squaredNorm();
  } else {
    // The image axes (camera.cpp's image_axis) from the exact camera by imaging four points.
    const Point2 o = c.image(Point3(0, 0, 0)), X = c.image(Point3(1, 0, 0)), Y = c.image(Point3(0, 1, 0)),
                 Z = c.image(Point3(0, 0, 1));
    const double ox = CGAL::to_double(o.x()), oy = CGAL::to_double(o.y());
    axis_r = Vec3(CGAL::to_double(X.x()) - ox, CGAL::to_double(Y.x()) - ox, CGAL::to_double(Z.x()) - ox);
    axis_u = Vec3(CGAL::to_double(X.y()) - oy, CGAL::to_double(Y.y()) - oy, CGAL::to_double(Z.y()) - oy);
  }
}

}  // namespace sciagraph::shade
