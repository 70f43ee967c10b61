// OcclusionOptions::receivers (the `--receivers` study): faces outside the mask are Skipped with
// no pieces, and every chosen face gets exactly the map the full pass gives it, for a sun, a point
// light and the view pass: suite shadows_receivers.
#include "support.h"

#include "sciagraph/core/polygons.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

// Every third mesh's faces (the ground, mesh 0, among them).
std::vector<char> every_third_mesh(const Scene& s) {
  std::vector<char> m(s.faces.size(), 0);
  for (std::size_t i = 0; i < s.faces.size(); ++i) m[i] = s.faces[i].mesh_id % 3 == 0;
  return m;
}

bool same_region(const Region& a, const Region& b) { return symmetric_difference_area(a, b) == 0; }

}  // namespace

BOOST_AUTO_TEST_SUITE(shadows_receivers)

BOOST_AUTO_TEST_CASE(chosen_faces_get_the_full_map) {
  Scene s = random_city(40, 7);
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  s.lights.push_back(point_light({5, 3, 30}));
  const std::vector<char> mask = every_third_mesh(s);
  for (int l = 0; l < 2; ++l) {
    const OcclusionMap full = compute_shadows(s, l);
    OcclusionOptions opt;
    opt.receivers = mask;
    const OcclusionMap part = compute_shadows(s, l, opt);
    long long chosen = 0, shadowed = 0;
    for (std::size_t i = 0; i < s.faces.size(); ++i) {
      const FaceOcclusion& a = full.faces[i];
      const FaceOcclusion& b = part.faces[i];
      BOOST_TEST_CONTEXT("light " << l << " face " << i) {
        if (!mask[i]) {
          BOOST_CHECK(b.state == FaceState::Skipped);
          BOOST_CHECK(b.exposed.empty() && b.hidden.empty());
          BOOST_CHECK(CGAL::is_zero(b.exposed_area.planar) && CGAL::is_zero(b.hidden_area.planar));
          continue;
        }
        ++chosen;
        shadowed += !a.hidden.empty() && a.state == FaceState::Facing;
        BOOST_CHECK(a.state == b.state);
        BOOST_CHECK(a.exposed_area == b.exposed_area);
        BOOST_CHECK(a.hidden_area == b.hidden_area);
        BOOST_CHECK(same_region(a.hidden, b.hidden));
        BOOST_CHECK(a.occluders == b.occluders);
      }
    }
    BOOST_CHECK_GT(chosen, 20);
    BOOST_CHECK_GT(shadowed, 3);  // the comparison covers shadowed faces, not only lit ones
    BOOST_CHECK_LT(part.stats.candidate_pairs, full.stats.candidate_pairs);  // the broad phase ran from the chosen
  }
}

BOOST_AUTO_TEST_CASE(view_pass_draws_only_the_chosen_faces) {
  Scene s = random_city(25, 3);
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  const Camera cam = make_camera(camera_preset("perspective", s, 320, 240), &s);
  const std::vector<char> mask = every_third_mesh(s);
  const VisibleMap full = compute_visibility(s, cam);
  ViewOptions opt;
  opt.occlusion.receivers = mask;
  const VisibleMap part = compute_visibility(s, cam, opt);
  long long visible = 0;
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    BOOST_TEST_CONTEXT("face " << i) {
      if (!mask[i]) {
        BOOST_CHECK(part.faces[i].visible.empty());
        continue;
      }
      visible += !full.faces[i].visible.empty();
      BOOST_CHECK(same_region(full.faces[i].visible, part.faces[i].visible));
      BOOST_CHECK(full.shadows[0].faces[i].hidden_area == part.shadows[0].faces[i].hidden_area);
    }
  }
  for (const VisibleRegion& r : part.regions) BOOST_CHECK(mask[r.face]);
  BOOST_CHECK_GT(visible, 5);
}

BOOST_AUTO_TEST_SUITE_END()
