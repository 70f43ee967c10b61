// visibility.h — the view pass: the exact visible-face map from a camera.
//
// Inputs: a scene, an Camera, the scene's lights. The same occlusion engine as the light
// pass runs with the eye as the source (a point light at the eye, or a sun along the viewing
// direction toward the viewer): a face's "lit" part from the eye is its visible part. The
// visible part is clipped exactly to the window (the frustum's side planes, which also remove
// everything behind the eye), then split by each light's lit/shadow polygons — the light pass is
// run only on faces that are visible — and projected exactly to the image plane.
// Output: regions in image coordinates, pairwise disjoint (zero-area overlaps), each labelled
// with face index, face id, mesh id and lit/shadow per light; their union is the union of the
// projected faces inside the window. Everything is exact except timings and `to_pixel`.
#pragma once

#include "sciagraph/view/camera.h"
#include "sciagraph/light/occlusion.h"

#include <vector>

namespace sciagraph {

struct VisibleRegion {
  int face = 0;              ///< index into Scene::faces
  std::vector<char> lit;     ///< per light: 1 lit, 0 in shadow
  PolygonWithHoles2 image;   ///< exact image coordinates, counter-clockwise outer boundary
  PolygonWithHoles2 chart;   ///< the same region in the face's chart
  ExactArea area;            ///< 3D area of the region (on the face)
};

struct FaceVisibility {
  std::vector<PolygonWithHoles2> visible;  ///< in the face's chart, clipped to the window
  ExactArea visible_area;
};

struct ViewStats {
  long long visible_faces = 0, regions = 0, shadow_faces = 0;
  double seconds_view = 0, seconds_lights = 0, seconds_regions = 0, seconds_total = 0;
};

struct VisibleMap {
  std::vector<FaceVisibility> faces;   ///< parallel to Scene::faces
  std::vector<VisibleRegion> regions;
  OcclusionMap from_eye;               ///< occlusion from the eye (occluders = faces hiding it)
  std::vector<OcclusionMap> shadows;      ///< per light, computed on visible faces only
  ViewStats stats;
};

struct ViewOptions {
  /// Options of both passes (the eye's and the lights'). occlusion.receivers, if not empty:
  /// only those faces get a visible part, regions and shadows (the others still hide them).
  OcclusionOptions occlusion;
};

/// The view pass. \pre camera built by make_camera.
VisibleMap compute_visibility(const Scene& scene, const Camera& camera, const ViewOptions& opt = {});

/// The exact view oracle: the face first met by the exact ray from the eye through image point p
/// (parallel: along the viewing direction), or -1. Independent of compute_visibility.
int oracle_first_face(const Scene& scene, const Camera& camera, const Point2& p);

}  // namespace sciagraph
