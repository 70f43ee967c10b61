// View-pass benchmark: the generated city, one sun, a street-level and an aerial perspective
// camera. Prints the light pass alone (every face) and the full view (view pass, light pass on
// visible faces only, regions), and the ratio of the two. No assertions.
// Usage: bench_view [N ...] [--repeat K]
#include "sciagraph/view/camera.h"
#include "sciagraph/core/generate.h"
#include "sciagraph/view/visibility.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace sciagraph;

int main(int argc, char** argv) {
  std::vector<int> sizes;
  int repeat = 2;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--repeat" && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    else sizes.push_back(std::atoi(a.c_str()));
  }
  if (sizes.empty()) sizes = {1000, 4000};
  std::printf("%-7s %-8s %-8s %-9s %-9s %-9s %-9s %-9s %-8s %-7s\n", "boxes", "faces", "camera", "light_s",
              "view_s", "vlight_s", "region_s", "total_s", "visible", "ratio");
  for (int n : sizes) {
    Scene s = generate_city(n, 1);
    s.lights.push_back(sun_from_direction({0.4, -0.6, 0.7}));
    const double extent = 30.0 * std::sqrt(static_cast<double>(n));
    double light = 1e300;
    for (int r = 0; r < repeat; ++r) light = std::min(light, compute_shadows(s, 0).stats.seconds_total);
    struct Cam { const char* name; CameraSpec c; };
    CameraSpec street, aerial;
    street.type = aerial.type = CameraSpec::Type::Perspective;
    street.eye = {-10, -10, 1.7};
    street.target = {extent / 2, extent / 2, 5};
    street.fov_deg = 60;
    aerial.eye = {extent / 2, -extent * 0.6, extent * 0.8};
    aerial.target = {extent / 2, extent / 2, 0};
    aerial.fov_deg = 50;
    for (const Cam& cam : {Cam{"street", street}, Cam{"aerial", aerial}}) {
      const Camera ec = make_camera(cam.c);
      VisibleMap best;
      double total = 1e300;
      for (int r = 0; r < repeat; ++r) {
        VisibleMap vm = compute_visibility(s, ec);
        if (vm.stats.seconds_total < total) {
          total = vm.stats.seconds_total;
          best = std::move(vm);
        }
      }
      const ViewStats& st = best.stats;
      std::printf("%-7d %-8zu %-8s %-9.3f %-9.3f %-9.3f %-9.3f %-9.3f %-8lld %-7.2f\n", n, s.faces.size(), cam.name,
                  light, st.seconds_view, st.seconds_lights, st.seconds_regions, st.seconds_total,
                  st.visible_faces, st.seconds_total / light);
      std::fflush(stdout);
    }
  }
  std::printf("bench_view: %zu city sizes, 2 cameras each; ratio = whole view (view pass, light pass on visible faces, regions) / light pass on every face\n",
              sizes.size());
  return 0;
}
