// The degenerate-scene suite (data/degenerate/, lib/src/selftest.cpp) and the near-degenerate
// stress families, as tests: every case in every variant, and every family at every ε, must pass.
#include "sciagraph/check/selftest.h"

#include <boost/test/unit_test.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

using namespace sciagraph;
namespace fs = std::filesystem;

namespace {

const std::string kDir = std::string(SCIAGRAPH_DATA_DIR) + "/degenerate";

std::string failures(const SelftestReport& r) {
  std::ostringstream s;
  r.print_failures(s);
  return s.str();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(robustness)

BOOST_AUTO_TEST_CASE(selftest_all_cases_all_variants) {
  SelftestOptions opt;
  opt.data_dir = kDir;
  opt.points_per_face = 16;
  const SelftestReport r = run_selftest(opt);
  std::ostringstream table;
  r.print_table(table);
  BOOST_TEST_MESSAGE(table.str());
  BOOST_CHECK_MESSAGE(r.ok(), "selftest failures:\n" << table.str() << failures(r));
  BOOST_CHECK_GE(r.cases.size(), 22u);
  // Every case ran every variant (an error case too: each variant must raise its InputError).
  for (const auto& c : r.cases)
    BOOST_TEST_CONTEXT(c.name) { BOOST_CHECK_EQUAL(c.variants.size(), selftest_variant_names().size()); }
  // The table ends with the summary line in the documented form.
  const std::string t = table.str();
  const std::string last = "selftest: " + std::to_string(r.passed()) + " passed, " + std::to_string(r.failed()) + " failed\n";
  BOOST_CHECK(t.size() >= last.size() && t.compare(t.size() - last.size(), last.size(), last) == 0);
}

BOOST_AUTO_TEST_CASE(every_case_file_as_given) {
  // One check per file in data/degenerate (the base case and its expected answers), so that a
  // failure names the file.
  int n = 0;
  for (const auto& e : fs::directory_iterator(kDir)) {
    const std::string name = e.path().filename().string();
    if (e.path().extension() != ".json" || name.find(".expected.") != std::string::npos) continue;
    ++n;
    BOOST_TEST_CONTEXT(name) {
      SelftestOptions opt;
      opt.data_dir = kDir;
      opt.points_per_face = 32;
      opt.cases = {e.path().stem().string()};
      opt.variants = {"as given"};
      const SelftestReport r = run_selftest(opt);
      BOOST_REQUIRE_EQUAL(r.cases.size(), 1u);
      BOOST_CHECK_MESSAGE(r.cases[0].passed(), failures(r));
      BOOST_CHECK(fs::exists(e.path().parent_path() / (e.path().stem().string() + ".expected.json")));
      BOOST_CHECK(!r.cases[0].comment.empty());
    }
  }
  BOOST_CHECK_GE(n, 22);
}

BOOST_AUTO_TEST_CASE(stress_families) {
  const StressReport r = run_stress();
  std::ostringstream table;
  r.print_table(table);
  BOOST_TEST_MESSAGE(table.str());
  BOOST_CHECK_MESSAGE(r.ok(), "stress failures:\n" << table.str());
  BOOST_CHECK_EQUAL(r.rows.size(), 8u * 13u);
  for (const auto& row : r.rows) BOOST_CHECK_GT(row.points, 0);
}

BOOST_AUTO_TEST_CASE(a_wrong_expectation_is_caught) {
  // The suite can fail: a case whose expected answer is wrong, and one whose scene is unreadable.
  const fs::path dir = fs::temp_directory_path() / ("sciagraph_selftest_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream(dir / "square.json") << R"({"comment": "a square under a square",
      "meshes": [{"vertices": [[0,0,0],[4,0,0],[4,4,0],[0,4,0]], "faces": [[0,1,2,3]]},
                 {"vertices": [[1,1,1],[2,1,1],[2,2,1],[1,2,1]], "faces": [[0,1,2,3]]}],
      "lights": [{"type": "sun", "direction": [0, 0, 1]}]})";
    std::ofstream(dir / "square.expected.json")
        << R"({"scene": "square.json", "lights": [{"light": 0, "faces": [{"face_id": 0, "shadow_area": "2"}]}]})";
    std::ofstream(dir / "broken.json") << R"({"meshes": [{"vertices": [[0,0,0]], "faces": [[0,0,7]]}]})";
  }
  SelftestOptions opt;
  opt.data_dir = dir.string();
  opt.points_per_face = 2;
  opt.variants = {"as given", "rot-z 3-4-5", "split"};
  const SelftestReport r = run_selftest(opt);
  fs::remove_all(dir);
  BOOST_REQUIRE_EQUAL(r.cases.size(), 2u);
  BOOST_CHECK_EQUAL(r.failed(), 2);
  BOOST_CHECK(!r.cases[0].variants.at(0).exception.empty());                // broken.json: index 7
  BOOST_CHECK_EQUAL(r.cases[1].variants.at(0).failed_invariants, 1);        // shadow 1, not 2
  BOOST_CHECK_EQUAL(r.cases[1].variants.size(), 3u);
  BOOST_CHECK(r.cases[1].variants.at(1).passed());  // the rotated variant agrees with the base
  std::ostringstream t;
  r.print_table(t);
  BOOST_CHECK(t.str().find("selftest: 0 passed, 2 failed") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
