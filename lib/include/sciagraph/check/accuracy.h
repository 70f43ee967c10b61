// accuracy.h — run time against error: the exact light pass and the floating-point baselines
// (baselines.h) measured on one scene and light (`sciagraph bench`, docs/benchmarks.md).
//
// Contract. `make_reference` runs the exact light pass once and draws the sample points every
// method is judged on: K random rational points per face (sample_face), each classified by the
// exact map (a point on a map boundary is dropped: its class is not defined), with the exact
// oracle (oracle_in_shadow) re-deciding the first `oracle_points` of them — the exact row's
// misclassified count is its disagreement with the oracle, which must be 0.
// `measure` times Method::run and compares the method's answers with the reference:
//   per-face area error  e_f = |Ŝ_f − S_f| / A_f   (Ŝ estimated, S exact 3D shadow area, A face area)
//   total area error     |ΣŜ − ΣS| / ΣS           (Σ|Ŝ_f − S_f| / ΣA when ΣS = 0)
//   misclassified        sample points the method puts on the wrong side, / points.
// Faces the method gives no answer for (NaN) are counted and left out of the errors. Only the
// exact areas and classifications are exact here; the errors themselves are doubles.
// `run_isolated` runs a measurement in a child process (fork) with a time limit, so that a
// method that crashes or hangs on a degenerate scene is counted, not fatal.
#pragma once

#include "sciagraph/baselines/baselines.h"
#include "sciagraph/light/occlusion.h"

#include <functional>
#include <iosfwd>
#include <string>
#include <vector>

namespace sciagraph {

struct AccuracyOptions {
  int points_per_face = 16;  ///< K sample points per face
  int oracle_points = 400;   ///< points re-decided by the exact oracle (the exact row's check)
  unsigned seed = 1;
  int jobs = 0;              ///< the exact light pass's processes (OcclusionOptions::jobs)
};

struct SamplePoint {
  int face = 0;
  Point2 chart;          ///< exact, in the face's chart
  Vec3d p{0, 0, 0};      ///< the lifted point as doubles
  bool shadow = false;   ///< the exact answer
};

struct Reference {
  OcclusionMap map;
  double seconds = 0;                 ///< the exact light pass's run time
  std::vector<double> hidden_area;    ///< exact 3D shadow areas, rounded
  std::vector<double> face_area;      ///< exact 3D face areas, rounded
  std::vector<SamplePoint> points;    ///< off every map boundary
  long long on_boundary = 0;          ///< sampled points dropped (on a map boundary)
  long long oracle_checked = 0, oracle_disagreements = 0;
};

Reference make_reference(const Scene& scene, int light, const AccuracyOptions& opt = {});

struct AccuracyRow {
  std::string scene, light, method, engine, parameter;
  double parameter_value = 0;
  int faces = 0;
  double seconds = 0;
  double shadow_exact = 0, shadow_estimated = 0;  ///< totals, 3D area
  double total_error = 0, mean_face_error = 0, max_face_error = 0;
  long long points = 0, misclassified = 0;
  long long exceptions = 0, nan_faces = 0;
  std::string status = "ok";  ///< ok | partial (NaN faces) | exception | crash | timeout
  std::string message;
  double misclassified_fraction() const { return points ? double(misclassified) / double(points) : 0; }
  /// A wrong answer on a scene where exactness is expected: any misclassified point, or a face
  /// whose area error exceeds `tol` (relative to the face's area), or no answer at all.
  bool wrong(double tol = 1e-9) const;
};

/// The exact method's row (time = the reference's light pass; errors 0 by construction;
/// misclassified = disagreements with the exact oracle).
AccuracyRow exact_row(const Scene& scene, const Reference& ref);

/// Time method.run on the scene and light and compare with the reference.
AccuracyRow measure(const Scene& scene, const baselines::FloatScene& fs, int light, const Reference& ref,
                    baselines::Method& method);

/// Run `fn` in a child process with a time limit; a crash (signal) or a timeout gives a row with
/// status "crash" / "timeout" and `fallback`'s names. In process when fork fails or the
/// environment sets SCIAGRAPH_BENCH_IN_PROCESS=1 (for a debugger).
AccuracyRow run_isolated(const std::function<AccuracyRow()>& fn, const AccuracyRow& fallback, double seconds_limit);

/// CSV with a header line; one line per row.
void write_csv(std::ostream& os, const std::vector<AccuracyRow>& rows);
/// SVG log–log plots of run time against the total area error, the mean per-face area error and
/// the misclassified fraction, one series per method (error 0 — the exact method — drawn on a
/// "0" line below the axes; partial answers hollow).
void write_plot_svg(std::ostream& os, const std::vector<AccuracyRow>& rows, const std::string& title);

}  // namespace sciagraph
