// selftest.h — the degenerate-scene suite and the near-degenerate stress families, as a library
// function (`sciagraph selftest`, tests/robustness, docs/robustness.md).
//
// Contract. `run_selftest` loads every case file NAME.json of a directory (default
// data/degenerate of the source tree; scene files, docs/formats.md, whose meshes carry no
// transform) and runs the light pass on each case in variants: as given; turned by the exact
// rational rotations of the Pythagorean triples 3-4-5, 5-12-13 and 8-15-17 about z and about x
// (integer matrices c·R, a similarity of ratio c); scaled by 2^-20, 2^20 and 3; offset by 1e6 and
// 1e7; meshes and faces in reverse order; every face split into triangles (fan of a convex face,
// the exact ear clipping of another). Variants are built on the JSON text and read through
// io::parse_scene; lights move with the scene, exactly. For every light of every variant and every
// face: exposed_area + hidden_area == area exactly and both equal the areas of the polygons;
// lit ∪ shadow == face and lit ∩ shadow has zero area (exact Booleans, polygons.h); the exact
// oracle (oracle_in_shadow) agrees with the map at K sampled rational points of the face and of
// every convex piece of its map (points on a map boundary are skipped and counted); for the
// exact similarities, every face's state and lit and shadow area² (planar²·scale_sq) equal the
// base case's times the factor (faces matched through the reordering; the triangles of a split
// face summed); with `paths`, the light pass's other code paths give the identical map.
// NAME.expected.json, when present, holds exact answers of the base case (states,
// shadow and lit areas as ExactArea::exact_string(), dropped and triangulated face counts), or
// the message fragment of the InputError that every variant must raise. Every exception is
// caught and recorded with its message. Everything checked is exact; only the times are not.
//
// `run_stress` runs families that approach a degeneracy by ε = 1e-3 … 1e-15 (a vertex
// approaching an edge in projection, a shadow edge approaching a face edge, the sun approaching a
// face's plane, a point light approaching a face's plane) and compares the exact shadow areas
// with closed forms in ε (as an exact rational), plus the oracle at sampled points.
#pragma once

#include "sciagraph/core/scene.h"

#include <functional>
#include <iosfwd>
#include <random>
#include <string>
#include <vector>

namespace sciagraph {

/// The data directory compiled in (SCIAGRAPH_DEFAULT_DATA_DIR: the source tree's data/).
std::string default_data_dir();

/// The variant names, in the order they run: "as given", "rot-z 3-4-5", … "split".
std::vector<std::string> selftest_variant_names();

struct SelftestOptions {
  std::string data_dir;               ///< case files; empty = default_data_dir() + "/degenerate"
  int points_per_face = 8;            ///< K: oracle points per face (and per convex map piece)
  unsigned seed = 1;                  ///< sampling seed
  std::vector<std::string> cases;     ///< only these case names (file stems); empty = all
  std::vector<std::string> variants;  ///< only these variants; empty = all ("as given" always runs)
  /// Also run the light pass's other code paths (convex_hulls=false, fast_booleans=false,
  /// early_cover=true) on every variant and require the identical map (states, exact areas,
  /// regions as sets).
  bool paths = true;
  std::function<void(const std::string&)> progress;  ///< called with each case name before it runs
};

struct SelftestVariantResult {
  std::string variant;
  int faces = 0, lights = 0;
  long long points = 0;         ///< oracle points compared
  long long on_boundary = 0;    ///< sampled points on a map boundary (skipped)
  long long disagreements = 0;  ///< map ≠ oracle
  int failed_invariants = 0;    ///< partition, area, similarity and expected-answer failures
  std::vector<std::string> failures;  ///< the first messages (at most 8)
  std::string exception;        ///< message of an unexpected exception (empty: none)
  std::string expected_error;   ///< message of the InputError the case expects, when raised
  double seconds = 0;
  bool passed() const { return disagreements == 0 && failed_invariants == 0 && exception.empty(); }
};

struct SelftestCaseResult {
  std::string name, file, comment;
  int faces = 0, lights = 0;  ///< of the case as given
  std::vector<SelftestVariantResult> variants;
  bool passed() const;
};

struct SelftestReport {
  std::vector<SelftestCaseResult> cases;
  double seconds = 0;
  int passed() const;
  int failed() const;
  bool ok() const { return failed() == 0 && !cases.empty(); }
  /// One row per case (variants aggregated), then "selftest: N passed, M failed".
  void print_table(std::ostream& os) const;
  /// Every failing variant with its messages (nothing when all passed).
  void print_failures(std::ostream& os) const;
};

/// Run the degenerate-case suite (see the contract). Never throws for a bad case file: a case
/// that cannot be read is a failed case with the message recorded. \throws InputError when the
/// directory holds no case file.
SelftestReport run_selftest(const SelftestOptions& opt = {});

struct StressOptions {
  int points_per_face = 16;  ///< oracle points per face and per convex map piece
  unsigned seed = 1;
  std::vector<double> eps;   ///< empty: 1e-3, 1e-4, …, 1e-15
};

struct StressRow {
  std::string family;       ///< e.g. "vertex->edge (gap)"
  double eps = 0;
  std::string quantity;     ///< the face area printed, e.g. "ground shadow"
  double area = 0;          ///< the exact pipeline's area, rounded for printing
  double expected = 0;      ///< the closed form, rounded for printing
  int checks = 0, failed_checks = 0;  ///< exact comparisons with closed forms (all faces listed)
  int failed_invariants = 0;          ///< partition failures (as in the suite)
  long long points = 0, disagreements = 0;
  std::string exception;
  std::vector<std::string> failures;
  double seconds = 0;
  bool ok() const {
    return failed_checks == 0 && failed_invariants == 0 && disagreements == 0 && exception.empty() && checks > 0;
  }
};

struct StressReport {
  std::vector<StressRow> rows;
  double seconds = 0;
  int passed() const;
  int failed() const;
  bool ok() const { return failed() == 0 && !rows.empty(); }
  /// One row per family and ε, then "stress: N passed, M failed".
  void print_table(std::ostream& os) const;
};

/// Run the near-degenerate stress families (see the contract).
StressReport run_stress(const StressOptions& opt = {});

/// Every scene the suite builds — each case in each variant, lights moved — handed to `visit`
/// (for other methods' checks, e.g. `sciagraph bench --robustness`). Cases that must raise an
/// InputError are skipped. \returns the number of scenes visited. \throws what reading throws.
using SelftestSceneVisitor =
    std::function<void(const std::string& case_name, const std::string& variant, const Scene& scene)>;
int for_each_selftest_scene(const SelftestOptions& opt, const SelftestSceneVisitor& visit);

/// Every stress family's scene at every ε, handed to `visit`. \returns the number visited.
using StressSceneVisitor = std::function<void(const std::string& family, double eps, const Scene& scene)>;
int for_each_stress_scene(const StressOptions& opt, const StressSceneVisitor& visit);

}  // namespace sciagraph
