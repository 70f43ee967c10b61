// io/vtk_write.h (private) — what the two VTK writers share (io/vtk.h): lifting a chart ring to
// one polygon cell (in interval arithmetic: doubles are the output), the face arrays every cell carries, and writing a vtkPolyData with VTK's XML
// writer or throwing InputError.
#pragma once

#include "core/lift_frame.h"
#include "sciagraph/core/scene.h"

#include <vtkIntArray.h>
#include <vtkNew.h>

#include <array>
#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

class vtkCellArray;
class vtkPoints;
class vtkPolyData;

namespace sciagraph::detail {

/// Probe the path first, so that an unwritable path is one clear error and not VTK's console
/// noise; then vtkXMLPolyDataWriter (appended, raw, zlib at level 1).
/// \throws InputError(path, "", "cannot write").
void write_vtp(const std::string& path, vtkPolyData* pd);

/// The cells of one polygon with holes (its outer ring, or hole_free_cells' triangles, which share
/// their corners) as polygon cells of `points` and `polys`. A ring of >= 3 vertices is one cell,
/// every vertex lifted (LiftFrame) in ring order; a corner seen before (the same lazy point, by
/// handle) reuses its point. Measured: the ground's lit piece of a one-mesh city of 10,000 boxes
/// is ~80,000 triangles, and lifting every triangle's corners anew (an exact evaluation and an
/// MPFR conversion each) was 60 % of writing its .vtp.
class SharedCorners {
 public:
  SharedCorners(vtkPoints* points, vtkCellArray* polys, const LiftFrame& f) : points_(points), polys_(polys), f_(f) {}
  /// Appends one cell. \returns its 3D area as a double (the chart area in interval arithmetic
  /// times the face's factor).
  double add(const Polygon2& ring);

 private:
  struct Corner {
    long long id;
    CGAL::Interval_nt<false> u, v;
  };
  vtkPoints* points_;
  vtkCellArray* polys_;
  const LiftFrame& f_;
  std::unordered_map<std::ptrdiff_t, Corner> corners_;  ///< by the point's handle (Handle::id)
};

/// The cell data naming the face of every cell: face_id, part, mesh_id, object (index into the
/// field data object_ids, -1 when the mesh is not a city object), semantic (index into the field
/// data semantic_names = Scene::semantics, -1 = none); when the scene has algebraic surfaces,
/// also tessellated (1 for a face of a surface's tessellation, Mesh::surface >= 0, else 0).
struct FaceArrays {
  vtkNew<vtkIntArray> face_id, part, mesh_id, object, semantic, tessellated;
  explicit FaceArrays(const Scene& scene);
  void add(const Face& f);  ///< one tuple of each, for face f
  void add_to(vtkPolyData* pd) const;  ///< the arrays as cell data

 private:
  std::vector<int> object_of_mesh_;
  std::vector<char> tessellated_mesh_;  ///< per mesh; empty when the scene has no surfaces
};

/// Field data `light_directions`: per entry 4 doubles x, y, z, w — a sun: its direction toward
/// the sun and w = 0; a point light: its position (× `unit`, Scene::unit) and w = 1; null (no
/// light known): 0, 0, 0, −1.
void add_light_directions(vtkPolyData* pd, const std::vector<const Light*>& lights, double unit = 1);

/// Field data joining the cells back to the city model: object_ids, object_types, object_parents
/// (each object's parent ids joined by ","), semantic_names, origin (3 doubles: real = point +
/// origin; points are written in real lengths, LiftFrame's unit), origin_exact (the origin's
/// exact decimals), crs (one string, "" when unknown).
void add_attribute_tables(vtkPolyData* pd, const Scene& scene);

}  // namespace sciagraph::detail
