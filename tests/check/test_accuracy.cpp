// The benchmark's measuring machinery (accuracy.h): errors computed as defined, the reference's
// points agree with the exact oracle, child processes that crash or hang are counted.
#include "sciagraph/check/accuracy.h"
#include "sciagraph/check/selftest.h"
#include "sciagraph/core/generate.h"

#include "support.h"

#include <boost/test/unit_test.hpp>

#include <csignal>
#include <sstream>
#include <thread>

using namespace sciagraph;

namespace {

// A method answering from the exact map, with an optional area offset and classification flip.
class FakeMethod : public baselines::Method {
 public:
  FakeMethod(const Reference& ref, double offset, bool flip) : ref_(ref), offset_(offset), flip_(flip) {}
  std::string name() const override { return "fake"; }
  std::string parameter() const override { return "P=1"; }
  double parameter_value() const override { return 1; }
  void run(const Scene&, const baselines::FloatScene&, const Light&) override {
    areas_ = ref_.hidden_area;
    for (double& a : areas_) a += offset_;
  }
  const std::vector<double>& shadow_areas() const override { return areas_; }
  bool in_shadow(int face, const Vec3d& p) const override {
    for (const auto& sp : ref_.points)
      if (sp.face == face && sp.p == p) return sp.shadow != flip_;
    BOOST_FAIL("a point the reference did not draw");
    return false;
  }

 private:
  const Reference& ref_;
  double offset_;
  bool flip_;
  std::vector<double> areas_;
};

Scene small_city() {
  Scene s = generate_city(12, 3);
  s.lights.push_back(sun_from_angles(135, 35));
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(accuracy)

BOOST_AUTO_TEST_CASE(reference_points_agree_with_the_exact_oracle) {
  const Scene s = small_city();
  AccuracyOptions o;
  o.points_per_face = 6;
  o.oracle_points = 1 << 30;
  const Reference ref = make_reference(s, 0, o);
  BOOST_TEST(static_cast<long long>(ref.points.size()) + ref.on_boundary ==
             static_cast<long long>(6 * s.faces.size()));
  BOOST_TEST(ref.oracle_checked == static_cast<long long>(ref.points.size()));
  BOOST_TEST(ref.oracle_disagreements == 0);
  long long shadowed = 0;
  for (const auto& p : ref.points) shadowed += p.shadow;
  BOOST_TEST(shadowed > 0);  // the sample sees both classes
  BOOST_TEST(shadowed < static_cast<long long>(ref.points.size()));
  const AccuracyRow ex = exact_row(s, ref);
  BOOST_TEST(ex.misclassified == 0);
  BOOST_TEST(ex.total_error == 0);
}

BOOST_AUTO_TEST_CASE(errors_are_computed_as_defined) {
  const Scene s = small_city();
  const Reference ref = make_reference(s, 0, {});
  const baselines::FloatScene fs;  // unused by the fake
  double total = 0, area = 0;
  for (std::size_t i = 0; i < ref.hidden_area.size(); ++i) total += ref.hidden_area[i], area += ref.face_area[i];
  {
    FakeMethod m(ref, 0, false);
    const AccuracyRow r = measure(s, fs, 0, ref, m);
    BOOST_TEST(r.total_error == 0);
    BOOST_TEST(r.max_face_error == 0);
    BOOST_TEST(r.misclassified == 0);
    BOOST_TEST(r.points == static_cast<long long>(ref.points.size()));
    BOOST_TEST(!r.wrong());
  }
  {
    const double d = 0.5;
    FakeMethod m(ref, d, true);
    const AccuracyRow r = measure(s, fs, 0, ref, m);
    const double n = static_cast<double>(ref.hidden_area.size());
    BOOST_TEST(r.total_error == std::abs(r.shadow_estimated - total) / total);
    BOOST_TEST(std::abs(r.shadow_estimated - (total + n * d)) <= 1e-9 * total);
    double maxe = 0;
    for (double a : ref.face_area) maxe = std::max(maxe, d / a);
    BOOST_TEST(r.max_face_error == maxe);
    BOOST_TEST(r.misclassified == r.points);
    BOOST_TEST(r.wrong());
  }
}

BOOST_AUTO_TEST_CASE(child_processes_round_trip_crash_and_time_out) {
  AccuracyRow fb;
  fb.scene = "s";
  fb.method = "m";
  AccuracyRow good;
  good.scene = "scene with\nnewline";
  good.light = "sun";
  good.method = "shadow-map";
  good.parameter = "R=256";
  good.parameter_value = 256;
  good.seconds = 0.125;
  good.total_error = 1.0 / 3.0;
  good.max_face_error = std::numeric_limits<double>::quiet_NaN();
  good.points = 1234567890123LL;
  good.misclassified = 7;
  good.exceptions = 2;
  good.status = "partial";
  const AccuracyRow back = run_isolated([&] { return good; }, fb, 10);
  BOOST_TEST(back.scene == "scene with newline");
  BOOST_TEST(back.parameter == "R=256");
  BOOST_TEST(back.total_error == 1.0 / 3.0);  // 17 digits round-trip a double
  BOOST_TEST(std::isnan(back.max_face_error));
  BOOST_TEST(back.points == good.points);
  BOOST_TEST(back.misclassified == 7);
  BOOST_TEST(back.status == "partial");

  const AccuracyRow crash = run_isolated([]() -> AccuracyRow { std::raise(SIGSEGV); return {}; }, fb, 10);
  BOOST_TEST(crash.status == "crash");
  BOOST_TEST(crash.scene == "s");
  const AccuracyRow thrown = run_isolated([]() -> AccuracyRow { throw std::runtime_error("boom"); }, fb, 10);
  BOOST_TEST(thrown.status == "exception");
  BOOST_TEST(thrown.message == "boom");
  const AccuracyRow slow = run_isolated(
      []() {
        std::this_thread::sleep_for(std::chrono::seconds(30));
        return AccuracyRow{};
      },
      fb, 0.3);
  BOOST_TEST(slow.status == "timeout");
}

BOOST_AUTO_TEST_CASE(csv_and_plot) {
  std::vector<AccuracyRow> rows(3);
  rows[0].method = "exact";
  rows[0].seconds = 0.2;
  rows[1].method = "shadow-map";
  rows[1].parameter = "R=256";
  rows[1].parameter_value = 256;
  rows[1].seconds = 0.01;
  rows[1].total_error = 0.1;
  rows[1].message = "say \"hi\", twice";
  rows[2] = rows[1];
  rows[2].parameter = "R=1024";
  rows[2].parameter_value = 1024;
  rows[2].seconds = 0.05;
  rows[2].total_error = 0.02;
  std::ostringstream csv, svg;
  write_csv(csv, rows);
  const std::string c = csv.str();
  BOOST_TEST(std::count(c.begin(), c.end(), '\n') == 4);
  BOOST_TEST(c.find("\"say \"\"hi\"\", twice\"") != std::string::npos);
  write_plot_svg(svg, rows, "t");
  const std::string p = svg.str();
  BOOST_TEST(p.find("<svg") == 0);
  BOOST_TEST(p.find(">shadow-map<") != std::string::npos);
  BOOST_TEST(p.find(">exact<") != std::string::npos);
  BOOST_TEST(p.find("R=1024") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(suite_and_stress_scenes_are_visited) {
  SelftestOptions so;
  so.variants = {"split"};
  std::vector<std::string> seen;
  const int n = for_each_selftest_scene(so, [&](const std::string& c, const std::string& v, const Scene& s) {
    BOOST_TEST(!s.faces.empty());
    BOOST_TEST(!s.lights.empty());
    seen.push_back(c + "/" + v);
  });
  BOOST_TEST(n == static_cast<int>(seen.size()));
  BOOST_TEST(n >= 2 * 20);  // as given + split, ~20 cases with scenes
  StressOptions st;
  st.eps = {1e-3, 1e-15};
  const int m = for_each_stress_scene(st, [](const std::string&, double, const Scene& s) { BOOST_TEST(!s.faces.empty()); });
  BOOST_TEST(m == 2 * 8);
}

BOOST_AUTO_TEST_SUITE_END()
