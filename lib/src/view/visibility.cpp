// view/visibility.cpp — the view pass (see visibility.h and docs/pipeline.md, "The observer's pass").
#include "sciagraph/view/visibility.h"

#include "sciagraph/core/polygons.h"

#include "sciagraph/view/window.h"

#include <algorithm>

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
    fv.visible_area = ExactArea{ft_zero(), f.area_scale_sq()};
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

// A region of a visible part, its lit flag and transmission factor per light so far.
struct Part {
  Region region;
  std::vector<char> lit;
  std::vector<double> transmit;
};
using Parts = std::vector<Part>;

// The visible part of face i split by every light's exposed / hidden parts; with transmission
// maps (light through glass), by each light's opaque shadow and its transparent faces' shadows.
Parts split_by_lights(const Scene& scene, int i, const Region& vis, const std::vector<OcclusionMap>& shadows,
                      const std::vector<TransmissionMap>& transmission) {
  const Face& f = scene.faces[i];
  const bool whole_face =
      !f.has_holes() && vis.size() == 1 && !vis[0].has_holes() && vis[0].outer_boundary() == f.polygon;
  Parts parts{{vis, {}, {}}};
  for (std::size_t l = 0; l < shadows.size(); ++l) {
    const FaceOcclusion& fs = shadows[l].faces[i];
    Parts next;
    for (auto& part : parts) {
      auto with = [&](Region r, double factor) {
        if (r.empty()) return;
        Part p{std::move(r), part.lit, part.transmit};
        p.lit.push_back(factor > 0);
        p.transmit.push_back(factor);
        next.push_back(std::move(p));
      };
      if (!transmission.empty()) {
        for (auto& tp : transmitted_parts(scene, transmission[l], i, part.region)) with(std::move(tp.region), tp.factor);
        continue;
      }
      if (whole_face && l == 0 && fs.state == FaceState::Facing && !fs.hidden.empty() && !fs.exposed.empty()) {
        // The whole face is visible: its lit and shadow parts are the regions, no Boolean.
        with(fs.exposed, 1);
        with(fs.hidden, 0);
        continue;
      }
      if (fs.state != FaceState::Facing || fs.hidden.empty()) {
        with(part.region, fs.state == FaceState::Facing ? 1 : 0);
      } else if (fs.exposed.empty()) {
        with(part.region, 0);
      } else {
        with(intersection(part.region, fs.hidden), 0);
        with(difference(part.region, fs.hidden), 1);
      }
    }
    parts = std::move(next);
  }
  return parts;
}

// The regions of region `reg` of face i, appended to `out`.
void add_regions(const Scene& scene, const Camera& camera, int i, const Region& reg, const VisibleMap& vm,
                 std::vector<VisibleRegion>& out) {
  const Face& f = scene.faces[i];
  for (auto& part : split_by_lights(scene, i, reg, vm.shadows, vm.transmission))
    for (auto& pwh : part.region) {
      VisibleRegion r;
      r.face = i;
      r.lit = part.lit;
      r.transmit = part.transmit;
      r.area = ExactArea{area(pwh), f.area_scale_sq()};
      r.image = to_image(f, camera, pwh);
      r.chart = std::move(pwh);
      out.push_back(std::move(r));
    }
}

// The transparent faces' visible parts, back to front (visibility.h, "overlays"): the depth-sort
// DAG of the visible transparent faces, from a pass from the eye in which only they occlude.
void add_overlays(const Scene& scene, const Camera& camera, const ViewOptions& opt, const std::vector<char>& inside,
                  const std::vector<char>& visible, VisibleMap& vm) {
  const std::size_t nf = scene.faces.size();
  std::vector<char> nodes(nf, 0), opaque(nf, 0);
  int count = 0;
  for (std::size_t i = 0; i < nf; ++i) {
    nodes[i] = visible[i] && vm.transparent[i];
    opaque[i] = !vm.transparent[i];
    count += nodes[i];
  }
  if (count == 0) return;
  OcclusionMap glass;
  if (count > 1) {
    OcclusionOptions g = opt.occlusion;
    g.back_faces_occlude = false;
    g.early_cover = false;  // complete occluder lists: they are the DAG's edges
    g.occluder_lists = true;
    g.receivers = nodes;
    g.occluders = inside;
    g.see_through = opaque;
    g.progress = {};
    if (camera.type == CameraSpec::Type::Perspective) g.point_frame = {camera.forward, camera.right, camera.up};
    glass = compute_occlusion(scene, camera.source(), g);
  }
  vm.overlay_order = depth_order(scene, camera, count > 1 ? glass : vm.from_eye, nodes);
  std::vector<int> pieces_of(nf, 0);
  for (const auto& p : vm.overlay_order.pieces) ++pieces_of[p.face];
  for (int k : vm.overlay_order.order) {
    const DepthPiece& piece = vm.overlay_order.pieces[k];
    const Region& vis = vm.faces[piece.face].visible;
    if (pieces_of[piece.face] == 1) {
      add_regions(scene, camera, piece.face, vis, vm, vm.overlays);
    } else {
      const Region part = intersection(vis, Region{PolygonWithHoles2(piece.chart)});
      if (!part.empty()) add_regions(scene, camera, piece.face, part, vm, vm.overlays);
    }
  }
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
  // Transparency: faces with kp > 0 receive but do not hide (see_through, exactly).
  vm.transparent = opt.transparency ? transparent_faces(scene) : std::vector<char>(nf, 0);
  bool any_transparent = false;
  for (std::size_t i = 0; i < nf; ++i) any_transparent |= inside[i] && vm.transparent[i];
  if (!any_transparent) vm.transparent.clear();
  OcclusionOptions vopt = opt.occlusion;
  vopt.back_faces_occlude = false;
  vopt.early_cover = true;
  vopt.receivers = inside;
  vopt.occluders = inside;
  if (any_transparent) {
    if (vopt.see_through.empty()) vopt.see_through.assign(nf, 0);
    for (std::size_t i = 0; i < nf; ++i) vopt.see_through[i] = vopt.see_through[i] || vm.transparent[i];
  }
  if (!opt.occlusion.receivers.empty())  // the faces asked for: the others still hide, but are not drawn
    for (std::size_t i = 0; i < nf; ++i) vopt.receivers[i] = vopt.receivers[i] && opt.occlusion.receivers[i];
  if (camera.type == CameraSpec::Type::Perspective) vopt.point_frame = {camera.forward, camera.right, camera.up};
  vm.from_eye = compute_occlusion(scene, camera.source(), vopt);

  // 2. Clip to the window.
  const std::vector<char> visible = clip_to_window(scene, frustum, vm);
  vm.stats.seconds_view = since(t0);

  // 3. The light pass on visible faces only; light through glass: the opaque faces' pass and
  //    one pass per transparent face (light/transmission.h).
  const auto tl = Clock::now();
  OcclusionOptions lopt = opt.occlusion;
  lopt.receivers = visible;
  std::vector<char> all_transparent;
  bool light_through = false;
  if (opt.light_through) {
    all_transparent = transparent_faces(scene);
    for (char t : all_transparent) light_through |= t != 0;
  }
  for (std::size_t l = 0; l < scene.lights.size(); ++l) {
    if (light_through) {
      vm.transmission.push_back(compute_transmission(scene, static_cast<int>(l), all_transparent, lopt));
      vm.shadows.push_back(vm.transmission.back().opaque);
    } else {
      vm.shadows.push_back(compute_shadows(scene, static_cast<int>(l), lopt));
    }
  }
  vm.stats.seconds_lights = since(tl);

  // 4. Regions: visible parts of opaque faces split by every light's lit/shadow parts, projected
  //    to the image; then the transparent faces' overlays, back to front.
  const auto tr = Clock::now();
  for (std::size_t i = 0; i < nf; ++i) {
    if (!visible[i] || (any_transparent && vm.transparent[i])) continue;
    add_regions(scene, camera, static_cast<int>(i), vm.faces[i].visible, vm, vm.regions);
  }
  vm.stats.regions = static_cast<long long>(vm.regions.size());
  for (const auto& m : vm.shadows)
    for (std::size_t i = 0; i < nf; ++i) vm.stats.shadow_faces += visible[i] && !m.faces[i].hidden.empty();
  vm.stats.seconds_regions = since(tr);
  if (any_transparent) {
    const auto tt = Clock::now();
    add_overlays(scene, camera, opt, inside, visible, vm);
    vm.stats.overlays = static_cast<long long>(vm.overlays.size());
    vm.stats.seconds_overlays = since(tt);
  }
  vm.stats.seconds_total = since(t0);
  return vm;
}

std::vector<int> oracle_faces_on_ray(const Scene& scene, const Camera& camera, const Point2& p) {
  const auto [X0, d] = camera.line_of_sight(p);
  const bool ray = camera.type == CameraSpec::Type::Perspective;
  std::vector<std::pair<FT, int>> hits;
  for (std::size_t j = 0; j < scene.faces.size(); ++j) {
    const Face& f = scene.faces[j];
    const FT nd = f.normal * d;
    if (CGAL::is_zero(nd)) continue;
    if (CGAL::is_positive(nd) && !scene.meshes[f.mesh_id].material.two_sided) continue;
    const FT t = -(f.plane.a() * X0.x() + f.plane.b() * X0.y() + f.plane.c() * X0.z() + f.plane.d()) /
                 (f.plane.a() * d.x() + f.plane.b() * d.y() + f.plane.c() * d.z());
    if (ray && !CGAL::is_positive(t)) continue;
    if (f.contains(f.chart(X0 + t * d))) hits.emplace_back(t, static_cast<int>(j));
  }
  std::sort(hits.begin(), hits.end());
  std::vector<int> out;
  for (const auto& h : hits) out.push_back(h.second);
  return out;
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
