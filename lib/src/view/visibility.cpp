// view/visibility.cpp — the view pass (see visibility.h and docs/pipeline.md, "The observer's pass").
#include "sciagraph/view/visibility.h"

#include "sciagraph/core/polygons.h"

#include "sciagraph/view/window.h"

#include <chrono>

namespace sciagraph {

using detail::window_in_chart;

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

PolygonWithHoles2 to_image(const Face& f, const Camera& cam, const PolygonWithHoles2& chart) {
  auto ring = [&](const Polygon2& r) {
    std::vector<Point2> pts;
    pts.reserve(r.size());
    for (const auto& p : r.container()) pts.push_back(cam.image(f.lift(p)));
    return Polygon2(pts.begin(), pts.end());
  };
  Polygon2 outer = ring(chart.outer_boundary());
  const bool flip = outer.orientation() == CGAL::CLOCKWISE;  // a two-sided face seen from behind
  if (flip) outer.reverse_orientation();
  PolygonWithHoles2 out(outer);
  for (auto h = chart.holes_begin(); h != chart.holes_end(); ++h) {
    Polygon2 hr = ring(*h);
    if (flip) hr.reverse_orientation();
    out.add_hole(hr);
  }
  return out;
}

// Faces wholly outside the frustum (every vertex on or outside one of its planes) can neither
// be seen nor hide anything seen: the frustum is convex and so are lines of sight.
std::vector<char> inside_frustum(const Scene& scene, const std::vector<Plane3>& frustum) {
  std::vector<char> inside(scene.faces.size(), 1);
  for (std::size_t i = 0; i < scene.faces.size(); ++i)
    for (const auto& pl : frustum) {
      bool out = true;
      for (const auto& p : scene.faces[i].vertices)
        if (pl.oriented_side(p) == CGAL::ON_POSITIVE_SIDE) { out = false; break; }
      if (out) { inside[i] = 0; break; }
    }
  return inside;
}

// Step 2: each face's part exposed to the eye, clipped to the window; returns the visible faces.
std::vector<char> clip_to_window(const Scene& scene, const std::vector<Plane3>& frustum, VisibleMap& vm) {
  std::vector<char> visible(scene.faces.size(), 0);
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    FaceVisibility& fv = vm.faces[i];
    fv.visible_area = ExactArea{0, f.area_scale_sq()};
    const FaceOcclusion& vs = vm.from_eye.faces[i];
    if (vs.state != FaceState::Facing || vs.exposed.empty()) continue;
    bool whole = false;
    const std::vector<Point2> k = window_in_chart(f, frustum, whole);
    if (whole) {
      fv.visible = vs.exposed;
    } else if (k.size() >= 3) {
      fv.visible = intersection(vs.exposed, Region{PolygonWithHoles2(Polygon2(k.begin(), k.end()))});
    }
    fv.visible_area.planar = area(fv.visible);
    visible[i] = !fv.visible.empty();
    vm.stats.visible_faces += visible[i];
  }
  return visible;
}

using Parts = std::vector<std::pair<Region, std::vector<char>>>;  // region, lit flag per light so far

// The visible part of face i split by every light's exposed / hidden parts.
Parts split_by_lights(const Face& f, int i, const Region& vis, const std::vector<OcclusionMap>& shadows) {
  const bool whole_face =
      !f.has_holes() && vis.size() == 1 && !vis[0].has_holes() && vis[0].outer_boundary() == f.polygon;
  Parts parts{{vis, {}}};
  for (std::size_t l = 0; l < shadows.size(); ++l) {
    const FaceOcclusion& fs = shadows[l].faces[i];
    Parts next;
    for (auto& part : parts) {
      // Not a structured binding: C++17 lambdas cannot capture one (Clang rejects `with`).
      auto& reg = part.first;
      auto& flags = part.second;
      if (whole_face && l == 0 && fs.state == FaceState::Facing && !fs.hidden.empty() && !fs.exposed.empty()) {
        // The whole face is visible: its lit and shadow parts are the regions, no Boolean.
        std::vector<char> lit1{1}, lit0{0};
        next.emplace_back(fs.exposed, lit1);
        next.emplace_back(fs.hidden, lit0);
        continue;
      }
      auto with = [&](Region r, char lit) {
        if (r.empty()) return;
        std::vector<char> fl = flags;
        fl.push_back(lit);
        next.emplace_back(std::move(r), std::move(fl));
      };
      if (fs.state != FaceState::Facing || fs.hidden.empty()) {
        with(reg, fs.state == FaceState::Facing ? 1 : 0);
      } else if (fs.exposed.empty()) {
        with(reg, 0);
      } else {
        with(intersection(reg, fs.hidden), 0);
        with(difference(reg, fs.hidden), 1);
      }
    }
    parts = std::move(next);
  }
  return parts;
}

}  // namespace

VisibleMap compute_visibility(const Scene& scene, const Camera& camera, const ViewOptions& opt) {
  const auto t0 = Clock::now();
  VisibleMap vm;
  const std::size_t nf = scene.faces.size();
  vm.faces.resize(nf);

  // 1. Occlusion from the eye: a face's exposed part is its visible part. One-sided faces seen
  //    from behind are culled and hide nothing (back_faces_occlude = false); faces outside the
  //    frustum are neither receivers nor occluders.
  const std::vector<Plane3> frustum = camera.frustum();
  const std::vector<char> inside = inside_frustum(scene, frustum);
  OcclusionOptions vopt = opt.occlusion;
  vopt.back_faces_occlude = false;
  vopt.early_cover = true;
  vopt.receivers = inside;
  vopt.occluders = inside;
  if (!opt.occlusion.receivers.empty())  // the faces asked for: the others still hide, but are not drawn
    for (std::size_t i = 0; i < nf; ++i) vopt.receivers[i] = vopt.receivers[i] && opt.occlusion.receivers[i];
  if (camera.type == CameraSpec::Type::Perspective) vopt.point_frame = {camera.forward, camera.right, camera.up};
  vm.from_eye = compute_occlusion(scene, camera.source(), vopt);

  // 2. Clip to the window.
  const std::vector<char> visible = clip_to_window(scene, frustum, vm);
  vm.stats.seconds_view = since(t0);

  // 3. The light pass on visible faces only.
  const auto tl = Clock::now();
  OcclusionOptions lopt = opt.occlusion;
  lopt.receivers = visible;
  for (std::size_t l = 0; l < scene.lights.size(); ++l)
    vm.shadows.push_back(compute_shadows(scene, static_cast<int>(l), lopt));
  vm.stats.seconds_lights = since(tl);

  // 4. Regions: visible parts split by every light's lit/shadow parts, projected to the image.
  const auto tr = Clock::now();
  for (std::size_t i = 0; i < nf; ++i) {
    if (!visible[i]) continue;
    const Face& f = scene.faces[i];
    for (auto& [reg, flags] : split_by_lights(f, static_cast<int>(i), vm.faces[i].visible, vm.shadows))
      for (auto& pwh : reg) {
        VisibleRegion r;
        r.face = static_cast<int>(i);
        r.lit = flags;
        r.area = ExactArea{area(pwh), f.area_scale_sq()};
        r.image = to_image(f, camera, pwh);
        r.chart = std::move(pwh);
        vm.regions.push_back(std::move(r));
      }
  }
  vm.stats.regions = static_cast<long long>(vm.regions.size());
  for (const auto& m : vm.shadows)
    for (std::size_t i = 0; i < nf; ++i) vm.stats.shadow_faces += visible[i] && !m.faces[i].hidden.empty();
  vm.stats.seconds_regions = since(tr);
  vm.stats.seconds_total = since(t0);
  return vm;
}

int oracle_first_face(const Scene& scene, const Camera& camera, const Point2& p) {
  const auto [X0, d] = camera.line_of_sight(p);
  const bool ray = camera.type == CameraSpec::Type::Perspective;
  int best = -1;
  FT best_t = 0;
  for (std::size_t j = 0; j < scene.faces.size(); ++j) {
    const Face& f = scene.faces[j];
    const FT nd = f.normal * d;
    if (CGAL::is_zero(nd)) continue;  // edge-on: never seen
    const bool two = scene.meshes[f.mesh_id].material.two_sided;
    if (CGAL::is_positive(nd) && !two) continue;  // seen from behind: culled, hides nothing
    const FT t = -(f.plane.a() * X0.x() + f.plane.b() * X0.y() + f.plane.c() * X0.z() + f.plane.d()) /
                 (f.plane.a() * d.x() + f.plane.b() * d.y() + f.plane.c() * d.z());
    if (ray && !CGAL::is_positive(t)) continue;
    if (best >= 0 && !(t < best_t)) continue;
    const Point3 Y = X0 + t * d;
    if (!f.contains(f.chart(Y))) continue;
    best = static_cast<int>(j);
    best_t = t;
  }
  return best;
}

}  // namespace sciagraph
