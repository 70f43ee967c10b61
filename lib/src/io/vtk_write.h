// io/vtk_write.h (private) — what the two VTK writers share (io/vtk.h): lifting a chart ring to
// one polygon cell, the face arrays every cell carries, and writing a vtkPolyData with VTK's XML
// writer or throwing InputError.
#pragma once

#include "sciagraph/core/scene.h"

#include <vtkIntArray.h>
#include <vtkNew.h>

#include <string>
#include <vector>

class vtkCellArray;
class vtkPoints;
class vtkPolyData;

namespace sciagraph::detail {

/// Probe the path first, so that an unwritable path is one clear error and not VTK's console
/// noise; then vtkXMLPolyDataWriter (appended, raw). \throws InputError(path, "", "cannot write").
void write_vtp(const std::string& path, vtkPolyData* pd);

/// Appends chart ring `ring` of face f (>= 3 vertices) as one polygon cell: every vertex lifted
/// exactly (Face::lift), then converted to double and appended to `points`, in ring order.
/// \returns the cell's 3D area (the exact chart area times the face's factor, as a double).
double add_lifted_cell(vtkPoints* points, vtkCellArray* polys, const Face& f, const Polygon2& ring);

/// The cell data naming the face of every cell: face_id, part, mesh_id, object (index into the
/// field data object_ids, -1 when the mesh is not a city object), semantic (index into the field
/// data semantic_names = Scene::semantics, -1 = none).
struct FaceArrays {
  vtkNew<vtkIntArray> face_id, part, mesh_id, object, semantic;
  explicit FaceArrays(const Scene& scene);
  void add(const Face& f);  ///< one tuple of each, for face f
  void add_to(vtkPolyData* pd) const;  ///< the five arrays as cell data

 private:
  std::vector<int> object_of_mesh_;
};

/// Field data joining the cells back to the city model: object_ids, object_types, object_parents
/// (each object's parent ids joined by ","), semantic_names, origin (3 doubles: real = point +
/// origin), origin_exact (the origin's exact decimals), crs (one string, "" when unknown).
void add_attribute_tables(vtkPolyData* pd, const Scene& scene);

}  // namespace sciagraph::detail
