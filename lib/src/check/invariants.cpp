// check/invariants.cpp — the exact invariants of an occlusion map (see invariants.h).
#include "sciagraph/check/invariants.h"

#include "sciagraph/core/generate.h"
#include "sciagraph/core/polygons.h"

#include <iomanip>
#include <sstream>

namespace sciagraph {

std::string point_string(const Point2& p) {
  std::ostringstream s;
  s << std::setprecision(17) << "(" << nearest_double(p.x()) << ", " << nearest_double(p.y()) << ")";
  return s.str();
}

bool same_cycle(const Polygon2& a, const Polygon2& b) {
  if (a.size() != b.size() || a.size() == 0) return false;
  const std::size_t n = a.size();
  for (std::size_t s = 0; s < n; ++s) {
    bool ok = true;
    for (std::size_t k = 0; k < n && ok; ++k) ok = a[(s + k) % n] == b[k];
    if (ok) return true;
  }
  return false;
}

bool is_whole_face(const std::vector<PolygonWithHoles2>& r, const Polygon2& face) {
  return r.size() == 1 && !r[0].has_holes() && same_cycle(r[0].outer_boundary(), face);
}

void check_map(const Scene& scene, const OcclusionMap& map, const Light& light, const MapCheckOptions& opt,
               std::mt19937& rng, const std::string& where, MapCheck& sink) {
  auto fail = [&](const std::string& m) {
    ++sink.failures;
    if (sink.on_failure) sink.on_failure(m);
  };
  auto disagree = [&](const std::string& m) {
    ++sink.disagreements;
    if (sink.on_disagreement) sink.on_disagreement(m);
  };
  if (map.faces.size() != scene.faces.size()) {
    fail(where + ": map has " + std::to_string(map.faces.size()) + " faces, scene " +
              std::to_string(scene.faces.size()));
    return;
  }
  const long long points0 = sink.points, boundary0 = sink.on_boundary;
  for (std::size_t i = 0; i < scene.faces.size(); ++i) {
    const Face& f = scene.faces[i];
    const FaceOcclusion& fs = map.faces[i];
    if (fs.state == FaceState::Skipped) continue;  // not a receiver of this map (OcclusionOptions::receivers)
    const std::string at = where + ": face " + std::to_string(i) + " (id " + std::to_string(f.face_id) +
                           (f.part ? "." + std::to_string(f.part) : std::string()) + ")";
    const FT fa = f.area().planar;
    if (!(fs.area == f.area())) fail(at + ": area differs from the face's");
    if (fs.exposed_area.planar + fs.hidden_area.planar != fa)
      fail(at + ": lit_area + shadow_area = " + rational_string(fs.exposed_area.planar + fs.hidden_area.planar) +
                " != area " + rational_string(fa));
    if (fs.exposed_area.planar != area(fs.exposed)) fail(at + ": lit_area differs from the lit polygons' area");
    if (fs.hidden_area.planar != area(fs.hidden))
      fail(at + ": shadow_area differs from the shadow polygons' area");
    for (const ExactArea* a : {&fs.exposed_area, &fs.hidden_area})
      if (!CGAL::is_zero(a->planar) && a->scale_sq != f.area_scale_sq())
        fail(at + ": area scale differs from the face's");
    for (const auto* region : {&fs.exposed, &fs.hidden})
      for (const auto& piece : *region)
        if (!CGAL::is_positive(area(piece)) || !CGAL::is_positive(area(piece.outer_boundary())))
          fail(at + ": a piece with non-positive area or a clockwise outer boundary");
    if (fs.state != FaceState::Facing && !fs.exposed.empty()) fail(at + ": not lit but has lit pieces");
    // lit ∪ shadow == face, lit ∩ shadow of zero area (exact Booleans unless trivially so).
    const Region face{f.region()};
    if (fs.exposed.empty() || fs.hidden.empty()) {
      const Region& r = fs.exposed.empty() ? fs.hidden : fs.exposed;
      if (!is_whole_face(r, f.polygon) && !CGAL::is_zero(symmetric_difference_area(r, face)))
        fail(at + ": lit ∪ shadow != face");
    } else {
      if (union_area({fs.exposed, fs.hidden, face}) != fa) fail(at + ": lit ∪ shadow extends outside the face");
      if (!CGAL::is_zero(intersection_area(fs.exposed, fs.hidden))) fail(at + ": lit ∩ shadow has area");
    }
    // The oracle at points of the face and of every convex piece of its map.
    std::vector<Point2> pts = sample_face(f, opt.points_per_face, rng);
    const int per_piece = opt.points_per_piece;
    for (const auto* region : {&fs.exposed, &fs.hidden})
      for (const auto& piece : *region) {
        if (per_piece <= 0) break;
        if (is_whole_face({piece}, f.polygon)) continue;
        for (const Point2& p : sample_piece(piece, per_piece, rng)) pts.push_back(p);
      }
    for (const Point2& p : pts) {
      ++sink.points;
      const int s = locate(fs.hidden, p), l = locate(fs.exposed, p);
      if (s == 0 || l == 0) { ++sink.on_boundary; continue; }
      if ((s == 1) == (l == 1)) {
        fail(at + ": point " + point_string(p) + (s == 1 ? " in both lit and shadow" : " in neither lit nor shadow"));
        continue;
      }
      const bool oracle = oracle_in_shadow(scene, static_cast<int>(i), p, light);
      if (oracle != (s == 1))
        disagree(at + ": point " + point_string(p) + ": map says " + (s == 1 ? "shadow" : "lit") + ", oracle " +
                      (oracle ? "shadow" : "lit"));
    }
  }
  // Fewer than a tenth of the points (+1) on boundaries, else the oracle
  // comparison says little.
  const long long pts = sink.points - points0, bd = sink.on_boundary - boundary0;
  if (opt.limit_boundary_samples && bd >= pts / 10 + 1)
    fail(where + ": too many sampled points on map boundaries (" + std::to_string(bd) + " of " +
              std::to_string(pts) + ")");
}

}  // namespace sciagraph
