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
// Transparency (docs/transparency.md; ViewOptions::transparency, on by default): a face whose
// material has kp > 0 is see-through for the eye — it receives but hides nothing — so `regions`
// hold the opaque faces only, still pairwise disjoint, and cover what is seen through glass; the
// transparent faces' visible parts (the parts no opaque face hides, split by each light like the
// regions) are `overlays`, ordered back to front by the depth-sort DAG of the transparent faces
// (view/depth_order.h; cycles split exactly, `overlay_order.resolved` false if some remain): a
// renderer composites I = kp·Ib + (1−kp)·I0 over the regions' image in that order. The lights
// still see transparent faces as opaque (glass casts full shadows) unless ViewOptions::
// light_through: then each region carries per light the transmission factor (light/
// transmission.h), the product of kp of the transparent faces crossed toward the light, exactly
// split where it changes. A scene without transparent faces gets the map it always had.
#pragma once

#include "sciagraph/view/camera.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/light/occlusion.h"
#include "sciagraph/light/transmission.h"

#include <vector>

namespace sciagraph {

struct VisibleRegion {
  int face = 0;              ///< index into Scene::faces
  std::vector<char> lit;     ///< per light: 1 lit, 0 in shadow
  /// Per light, parallel to `lit`: the fraction of the light that reaches the region — 1 lit,
  /// 0 in shadow, and with ViewOptions::light_through the product of kp of the transparent faces
  /// crossed toward the light (in ascending face index); always lit[l] == (transmit[l] > 0).
  std::vector<double> transmit;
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
  long long overlays = 0;  ///< transparent faces' regions
  double seconds_view = 0, seconds_lights = 0, seconds_regions = 0, seconds_total = 0;
  double seconds_overlays = 0;  ///< the transparent faces' DAG and overlays
};

struct VisibleMap {
  std::vector<FaceVisibility> faces;   ///< parallel to Scene::faces
  std::vector<VisibleRegion> regions;  ///< opaque faces only (every face without transparency)
  /// Transparent faces' visible parts (not hidden by opaque faces, in the window), split by the
  /// lights like `regions`, back to front: an overlay drawn later is nearer where two overlap.
  /// Overlays of different faces may overlap each other and the regions; never an opaque face
  /// in front of them. Empty without transparent faces.
  std::vector<VisibleRegion> overlays;
  /// Per face: 1 = see-through for the eye (kp > 0, transparency on); empty when no face inside
  /// the frustum is transparent.
  std::vector<char> transparent;
  /// The depth-sort DAG of the visible transparent faces, from a pass from the eye in which only
  /// they occlude; `overlays` follow its `order`, a split face's pieces each in its place.
  DepthOrder overlay_order;
  OcclusionMap from_eye;               ///< occlusion from the eye (occluders = faces hiding it;
                                       ///< with transparency, opaque faces only)
  std::vector<OcclusionMap> shadows;      ///< per light, computed on visible faces only (with
                                          ///< light_through: the opaque faces' pass)
  /// Per light, with light_through only: the opaque pass (= shadows[l]) and each transparent
  /// face's shadow on the visible faces.
  std::vector<TransmissionMap> transmission;
  ViewStats stats;
};

struct ViewOptions {
  /// Options of both passes (the eye's and the lights'). occlusion.receivers, if not empty:
  /// only those faces get a visible part, regions and shadows (the others still hide them).
  OcclusionOptions occlusion;
  /// Faces whose material has kp > 0 are see-through for the eye (receivers, not occluders):
  /// their visible parts are `overlays`, the opaque faces' are `regions`. false: every face is
  /// opaque for the eye (the map without transparency).
  bool transparency = true;
  /// Light through glass: in the lights' passes, faces with kp > 0 let the fraction kp of the
  /// light through (VisibleRegion::transmit; light/transmission.h); false: glass casts full
  /// shadows (transmit is 1 or 0, lit flags as without transparency). Costs one light pass per
  /// transparent face and light.
  bool light_through = false;
};

/// The view pass. \pre camera built by make_camera.
VisibleMap compute_visibility(const Scene& scene, const Camera& camera, const ViewOptions& opt = {});

/// The exact view oracle: the face first met by the exact ray from the eye through image point p
/// (parallel: along the viewing direction), or -1. Independent of compute_visibility.
int oracle_first_face(const Scene& scene, const Camera& camera, const Point2& p);

/// The exact view oracle for transparency: every face met by the exact line of sight through
/// image point p that is not culled (front-facing, or two-sided), nearest first (ties by index).
/// The first opaque one is the region's face at p; the transparent ones before it, reversed, are
/// the overlays at p in back-to-front order. Independent of compute_visibility.
std::vector<int> oracle_faces_on_ray(const Scene& scene, const Camera& camera, const Point2& p);

}  // namespace sciagraph
