// The light pass in worker processes (OcclusionOptions::jobs, light/workers.h): the same exact
// map for any number of processes; a failing worker is an error, never a hang or a zombie.
#include "support.h"

#include "sciagraph/core/generate.h"
#include "sciagraph/view/visibility.h"

#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

using namespace sciagraph;
using namespace sciagraph::test;

namespace {

OcclusionOptions with_jobs(int jobs) {
  OcclusionOptions o;
  o.jobs = jobs;
  o.jobs_min_pairs = 0;  // fork however small the scene
  return o;
}

// Every piece of `a` has one in `b` with the same outer cycle and the same holes (as sets).
bool same_pieces(const std::vector<PolygonWithHoles2>& a, const std::vector<PolygonWithHoles2>& b) {
  if (a.size() != b.size()) return false;
  std::vector<char> used(b.size(), 0);
  for (const auto& p : a) {
    bool found = false;
    for (std::size_t k = 0; k < b.size() && !found; ++k) {
      if (used[k] || !same_cycle(p.outer_boundary(), b[k].outer_boundary())) continue;
      if (p.number_of_holes() != b[k].number_of_holes()) continue;
      bool holes = true;
      for (auto h = p.holes_begin(); h != p.holes_end() && holes; ++h) {
        bool hf = false;
        for (auto g = b[k].holes_begin(); g != b[k].holes_end() && !hf; ++g) hf = same_cycle(*h, *g);
        holes = hf;
      }
      if (holes) found = used[k] = 1;
    }
    if (!found) return false;
  }
  return true;
}

// The whole map, exactly: states, the three exact areas (==), the pieces, the occluder lists and
// the counts.
void check_same_map(const OcclusionMap& a, const OcclusionMap& b) {
  BOOST_REQUIRE_EQUAL(a.faces.size(), b.faces.size());
  for (std::size_t i = 0; i < a.faces.size(); ++i) {
    const FaceOcclusion &x = a.faces[i], &y = b.faces[i];
    BOOST_TEST_CONTEXT("face " << i) {
      BOOST_CHECK(x.state == y.state);
      BOOST_CHECK(x.area == y.area);
      BOOST_CHECK(x.exposed_area == y.exposed_area);
      BOOST_CHECK(x.hidden_area == y.hidden_area);
      BOOST_CHECK(same_pieces(x.exposed, y.exposed));
      BOOST_CHECK(same_pieces(x.hidden, y.hidden));
      BOOST_CHECK(x.occluders == y.occluders);
      // The face's own scale, shared by its three areas in one process, is that same number
      // after the wire, not a copy: a copy is an exact leaf for the caller to build and for the
      // worker to evaluate (CGAL::identical on two numbers compares their addresses, so the wire
      // once sent every such field as a value).
      for (const FaceOcclusion* f : {&x, &y}) {
        BOOST_CHECK(f->exposed_area.scale_sq.identical(f->area.scale_sq));
        BOOST_CHECK(f->hidden_area.scale_sq.identical(f->area.scale_sq));
      }
    }
  }
  BOOST_CHECK_EQUAL(a.stats.receivers, b.stats.receivers);
  BOOST_CHECK_EQUAL(a.stats.exact_pairs, b.stats.exact_pairs);
  BOOST_CHECK_EQUAL(a.stats.no_candidates, b.stats.no_candidates);
  BOOST_CHECK_EQUAL(a.stats.booleans, b.stats.booleans);
  BOOST_CHECK_EQUAL(a.stats.hull_casts, b.stats.hull_casts);
}

// A fork leaves no child behind: every worker was reaped.
void check_no_children() {
  int status = 0;
  BOOST_CHECK_EQUAL(waitpid(-1, &status, WNOHANG), -1);
  BOOST_CHECK_EQUAL(errno, ECHILD);
}

void check_jobs_agree(const Scene& s) {
  for (std::size_t l = 0; l < s.lights.size(); ++l) {
    BOOST_TEST_CONTEXT("light " << l) {
      const OcclusionMap one = compute_shadows(s, static_cast<int>(l), with_jobs(1));
      BOOST_CHECK_EQUAL(one.stats.jobs, 1);
      long long shadowed = 0;
      for (const auto& f : one.faces) shadowed += f.state == FaceState::Facing && !f.hidden.empty();
      BOOST_CHECK_GT(shadowed, 0);  // something to get wrong
      for (int jobs : {2, 3}) {
        BOOST_TEST_CONTEXT("jobs " << jobs) {
          const OcclusionMap m = compute_shadows(s, static_cast<int>(l), with_jobs(jobs));
          BOOST_CHECK_EQUAL(m.stats.jobs, jobs);  // the workers did run
          check_same_map(one, m);
          if (jobs == 2) BOOST_CHECK_EQUAL(check_map(s, m, 3, 5).disagreements, 0);
        }
      }
    }
  }
  check_no_children();
}

// A plate at height z over [x0, x1]² with an n × n grid of square holes: a receiver with holes
// under the taller buildings' shadows and an occluder with holes over the rest.
RawMesh holed_plate(double x0, double x1, double z, int n) {
  RawMesh m;
  m.name = m.source = "plate";
  auto ring = [&](double a0, double b0, double a1, double b1) {
    std::vector<int> r;
    for (const auto& [x, y] : {std::pair{a0, b0}, {a1, b0}, {a1, b1}, {a0, b1}}) {
      r.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back({x, y, z});
    }
    return r;
  };
  m.faces.push_back(ring(x0, x0, x1, x1));
  m.holes.emplace_back();
  const double step = (x1 - x0) / n;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double a = x0 + i * step + step / 4, b = x0 + j * step + step / 4;
      m.holes.back().push_back(ring(a, b, a + step / 2, b + step / 2));
    }
  return m;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(shadows_jobs)

BOOST_AUTO_TEST_CASE(boxes_the_same_map_for_1_2_3_jobs) {
  Scene s = random_city(60, 3);
  s.lights.push_back(sun_from_direction({0.4, -0.6, 0.7}));  // doubles: long dyadic rationals
  s.lights.push_back(point_light({110, 95, 60}));
  check_jobs_agree(s);
}

BOOST_AUTO_TEST_CASE(realistic_city_the_same_map_for_1_2_3_jobs) {
  RealisticCityOptions o;
  o.buildings = 10;
  o.seed = 3;
  o.triangulate = true;
  Scene s = generate_realistic_city(o);
  s.lights.push_back(sun_from_direction({4, -7, 6}));
  s.lights.push_back(point_light({37.5, 41.25, 45}));
  check_jobs_agree(s);
}

BOOST_AUTO_TEST_CASE(faces_with_holes_the_same_map_for_1_2_3_jobs) {
  Scene s = random_city(40, 8, 160);
  add_mesh(s, holed_plate(20, 140, 12, 6));
  BOOST_REQUIRE(s.faces.back().has_holes());
  s.lights.push_back(sun_from_direction({3, -2, 7}));
  s.lights.push_back(point_light({80, 70, 60}));
  long long holed_pieces = 0;  // the wire carries holes
  for (const auto& f : compute_shadows(s, 0, with_jobs(1)).faces)
    for (const auto* v : {&f.exposed, &f.hidden})
      for (const auto& p : *v) holed_pieces += p.has_holes();
  BOOST_CHECK_GT(holed_pieces, 0);
  check_jobs_agree(s);
}

BOOST_AUTO_TEST_CASE(progress_counts_every_receiver_once) {
  Scene s = random_city(40, 5);
  s.lights.push_back(sun_from_direction({1, 2, 3}));
  OcclusionOptions o = with_jobs(2);
  long long last = 0, calls_at_total = 0, total_seen = -1;
  bool monotone = true;
  o.progress = [&](long long done, long long total) {
    monotone = monotone && done >= last && done <= total;
    last = done;
    total_seen = total;
    calls_at_total += done == total;
  };
  const OcclusionMap m = compute_shadows(s, 0, o);
  BOOST_CHECK_EQUAL(m.stats.jobs, 2);
  BOOST_CHECK(monotone);
  BOOST_CHECK_EQUAL(total_seen, m.stats.receivers);
  BOOST_CHECK_EQUAL(last, m.stats.receivers);
  BOOST_CHECK_EQUAL(calls_at_total, 1);
}

// The heaviest receivers stay in this process (light_pass.cpp: a ground under a city, whose
// result is the costliest to send): a worker that met the ground would die here, so the pass
// succeeding says the ground was done in this process; the map is the one of a single process
// and progress still counts every receiver once.
BOOST_AUTO_TEST_CASE(the_ground_under_a_city_stays_in_this_process) {
  Scene s = random_city(320, 4);
  s.lights.push_back(sun_from_direction({0.4, -0.6, 0.7}));
  int ground = -1;
  for (std::size_t i = 0; i < s.faces.size(); ++i)
    if (s.meshes[s.faces[i].mesh_id].name == "ground") ground = static_cast<int>(i);
  BOOST_REQUIRE_GE(ground, 0);
  OcclusionOptions o = with_jobs(2);
  o.worker_hook = [ground](int, int face) {
    if (face == ground) raise(SIGKILL);
  };
  long long last = 0, total_seen = -1;
  o.progress = [&](long long done, long long total) {
    last = done;
    total_seen = total;
  };
  const OcclusionMap two = compute_shadows(s, 0, o);
  BOOST_CHECK_EQUAL(two.stats.jobs, 2);
  BOOST_CHECK_EQUAL(last, two.stats.receivers);
  BOOST_CHECK_EQUAL(total_seen, two.stats.receivers);
  const OcclusionMap one = compute_shadows(s, 0, with_jobs(1));
  BOOST_CHECK_GT(one.faces[ground].hidden.size(), 0u);
  check_same_map(one, two);
  check_no_children();
}

BOOST_AUTO_TEST_CASE(a_killed_worker_is_an_error_naming_the_signal) {
  Scene s = random_city(40, 5);
  s.lights.push_back(sun_from_direction({1, 2, 3}));
  OcclusionOptions o = with_jobs(2);
  o.worker_hook = [](int worker, int face) {
    if (worker == 1 && face < 0) raise(SIGTERM);
  };
  std::string msg;
  try {
    compute_shadows(s, 0, o);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  BOOST_TEST_MESSAGE(msg);
  BOOST_CHECK(msg.find("worker process 1 of 1 (pid ") != std::string::npos);
  BOOST_CHECK(msg.find("killed by signal " + std::to_string(SIGTERM)) != std::string::npos);
  check_no_children();
}

BOOST_AUTO_TEST_CASE(a_throwing_worker_is_an_error_with_its_message) {
  Scene s = random_city(40, 5);
  s.lights.push_back(point_light({50, 60, 70}));
  OcclusionOptions o = with_jobs(3);
  o.worker_hook = [](int worker, int face) {
    if (worker == 2) throw std::runtime_error("injected failure");
  };
  std::string msg;
  try {
    compute_shadows(s, 0, o);
  } catch (const std::runtime_error& e) {
    msg = e.what();
  }
  BOOST_TEST_MESSAGE(msg);
  BOOST_CHECK(msg.find("worker process 2 of 2 (pid ") != std::string::npos);
  BOOST_CHECK(msg.find("injected failure") != std::string::npos);
  check_no_children();
}

BOOST_AUTO_TEST_CASE(small_work_or_another_thread_stays_in_process) {
  Scene s = random_city(40, 5);
  s.lights.push_back(sun_from_direction({1, 2, 3}));
  OcclusionOptions small;
  small.jobs = 2;
  small.jobs_min_pairs = 1LL << 40;
  BOOST_CHECK_EQUAL(compute_shadows(s, 0, small).stats.jobs, 1);
  // fork copies only the calling thread: with another thread running, no workers.
  std::mutex mu;
  std::condition_variable cv;
  bool stop = false;
  std::thread t([&] {
    std::unique_lock<std::mutex> lock(mu);
    cv.wait(lock, [&] { return stop; });
  });
  const OcclusionMap m = compute_shadows(s, 0, with_jobs(2));
  {
    std::lock_guard<std::mutex> lock(mu);
    stop = true;
  }
  cv.notify_one();
  t.join();
  BOOST_CHECK_EQUAL(m.stats.jobs, 1);
  check_same_map(compute_shadows(s, 0, with_jobs(2)), m);
}

BOOST_AUTO_TEST_CASE(view_pass_the_same_for_1_and_2_jobs) {
  Scene s = random_city(40, 9);
  s.lights.push_back(sun_from_direction({0.4, -0.6, 0.7}));
  CameraSpec c = camera_preset("perspective", s, 400, 300);
  const Camera cam = make_camera(c, &s);
  ViewOptions one, two;
  one.occlusion = with_jobs(1);
  two.occlusion = with_jobs(2);
  const VisibleMap a = compute_visibility(s, cam, one), b = compute_visibility(s, cam, two);
  BOOST_CHECK_EQUAL(b.from_eye.stats.jobs, 2);
  check_same_map(a.from_eye, b.from_eye);
  BOOST_REQUIRE_EQUAL(a.shadows.size(), b.shadows.size());
  for (std::size_t l = 0; l < a.shadows.size(); ++l) check_same_map(a.shadows[l], b.shadows[l]);
  BOOST_REQUIRE_EQUAL(a.regions.size(), b.regions.size());
  for (std::size_t k = 0; k < a.regions.size(); ++k) BOOST_CHECK(a.regions[k].area == b.regions[k].area);
  check_no_children();
}

BOOST_AUTO_TEST_SUITE_END()
