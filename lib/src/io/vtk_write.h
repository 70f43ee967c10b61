// io/vtk_write.h (private) — what the two VTK writers share (io/vtk.h): lifting a chart ring to
// one polygon cell, the face arrays every cell carries, and writing a vtkPolyData with VTK's XML
// writer or throwing InputError.
#pragma once

#include "sciagraph/core/scene.h"

#include <vtkIntArray.h>
#include <vtkNew.h>

#include <string>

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

/// The cell data naming the face of every cell: face_id, part, mesh_id.
struct FaceArrays {
  vtkNew<vtkIntArray> face_id, part, mesh_id;
  FaceArrays();
  void add(const Face& f);  ///< one tuple of each, for face f
};

}  // namespace sciagraph::detail
