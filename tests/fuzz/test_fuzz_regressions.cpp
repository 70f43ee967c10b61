// Suite fuzz_regressions: every seed (data/fuzz/<target>/) and every regression input
// (data/fuzz/regressions/<target>/) through the fuzz targets' entry functions (fuzz_entries.h):
// each must return normally — bad input ends in a caught InputError, nothing else may leave.
#include "fuzz_entries.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using namespace sciagraph::fuzz;

namespace {

// The input files of a target, sorted: seeds, then regressions (README files skipped).
std::vector<fs::path> inputs(const std::string& target) {
  std::vector<fs::path> files;
  for (const fs::path& dir : {fs::path(SCIAGRAPH_DATA_DIR) / "fuzz" / target,
                             fs::path(SCIAGRAPH_DATA_DIR) / "fuzz" / "regressions" / target}) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> here;
    for (const auto& e : fs::directory_iterator(dir))
      if (e.is_regular_file() && e.path().filename() != "README.md") here.push_back(e.path());
    std::sort(here.begin(), here.end());
    files.insert(files.end(), here.begin(), here.end());
  }
  return files;
}

void run_all(const std::string& target, int (*entry)(const std::uint8_t*, std::size_t)) {
  const std::vector<fs::path> files = inputs(target);
  BOOST_TEST_MESSAGE(target << ": " << files.size() << " inputs");
  BOOST_CHECK(!files.empty());  // the seed corpus is part of the source tree
  for (const fs::path& file : files) {
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_TEST_CONTEXT(file.string()) {
      try {
        BOOST_CHECK_EQUAL(entry(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), 0);
      } catch (const FuzzViolation& e) {
        BOOST_ERROR("exact invariant violated: " << e.what());
      } catch (const std::exception& e) {
        BOOST_ERROR("unexpected exception: " << e.what());
      }
    }
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fuzz_regressions)

BOOST_AUTO_TEST_CASE(mesh) { run_all("fuzz_mesh", fuzz_mesh_one); }
BOOST_AUTO_TEST_CASE(scene) { run_all("fuzz_scene", fuzz_scene_one); }
BOOST_AUTO_TEST_CASE(light_pass) { run_all("fuzz_light_pass", fuzz_light_pass_one); }

BOOST_AUTO_TEST_SUITE_END()
