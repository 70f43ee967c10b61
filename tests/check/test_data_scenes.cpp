// Every data/scenes/NAME.expected.json is its own named CTest test (scene:NAME): the exact areas
// and states it lists must come out exactly, and every light of the scene must pass the
// partition and oracle checks. Run with `-- FILE` for one file, or without for all of them.
#include "support.h"

#include "sciagraph/io/scene_json.h"

#include <boost/test/unit_test.hpp>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>

using namespace sciagraph;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> expected_files() {
  auto& mts = boost::unit_test::framework::master_test_suite();
  std::vector<std::string> files;
  for (int i = 1; i < mts.argc; ++i) {
    std::string a = mts.argv[i];
    if (a.size() > 14 && a.substr(a.size() - 14) == ".expected.json") files.push_back(a);
  }
  if (files.empty())
    for (const auto& e : fs::directory_iterator(fs::path(SCIAGRAPH_DATA_DIR) / "scenes")) {
      const std::string p = e.path().string();
      if (p.size() > 14 && p.substr(p.size() - 14) == ".expected.json") files.push_back(p);
    }
  std::sort(files.begin(), files.end());
  return files;
}

void check_expected(const std::string& path) {
  std::ifstream in(path);
  BOOST_REQUIRE_MESSAGE(in, "cannot open " << path);
  const nlohmann::json ex = nlohmann::json::parse(in);
  const fs::path scene_path = fs::path(path).parent_path() / ex.at("scene").get<std::string>();
  const io::SceneFile sf = io::read_scene(scene_path.string());
  const Scene& s = sf.scene;
  BOOST_REQUIRE(!s.lights.empty());
  const std::vector<OcclusionMap> maps = test::check_scene(s, 8, 99);
  int checked = 0;
  for (const auto& l : ex.at("lights")) {
    const int li = l.at("light").get<int>();
    BOOST_REQUIRE_LT(li, static_cast<int>(maps.size()));
    for (const auto& f : l.at("faces")) {
      const int id = f.at("face_id").get<int>();
      auto it = std::find_if(s.faces.begin(), s.faces.end(), [&](const Face& x) { return x.face_id == id; });
      BOOST_REQUIRE_MESSAGE(it != s.faces.end(), "no face " << id);
      const FaceOcclusion& fs = maps[li].faces[static_cast<std::size_t>(it - s.faces.begin())];
      BOOST_TEST_CONTEXT(scene_path.filename().string() << " light " << li << " face " << id) {
        BOOST_CHECK_EQUAL(to_string(fs.state), f.at("state").get<std::string>());
        BOOST_CHECK_EQUAL(fs.hidden_area.exact_string(), f.at("shadow_area").get<std::string>());
        BOOST_CHECK_EQUAL(fs.exposed_area.exact_string(), f.at("lit_area").get<std::string>());
      }
      ++checked;
    }
  }
  BOOST_CHECK_GT(checked, 0);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(data_scenes)

BOOST_AUTO_TEST_CASE(expected_exact_answers) {
  const auto files = expected_files();
  BOOST_REQUIRE(!files.empty());
  for (const auto& f : files) {
    BOOST_TEST_MESSAGE("scene " << f);
    check_expected(f);
  }
}

BOOST_AUTO_TEST_SUITE_END()
