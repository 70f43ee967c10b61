// io/vtk_write.cpp — see io/vtk_write.h.
#include "io/vtk_write.h"

#include "sciagraph/core/error.h"

#include <vtkCellArray.h>
#include <vtkIdList.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkXMLPolyDataWriter.h>

#include <fstream>

namespace sciagraph::detail {

void write_vtp(const std::string& path, vtkPolyData* pd) {
  {
    std::ofstream probe(path, std::ios::binary | std::ios::trunc);
    if (!probe) throw InputError(path, "", "cannot write");
  }
  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(pd);
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff();
  if (writer->Write() != 1) throw InputError(path, "", "cannot write");
}

double add_lifted_cell(vtkPoints* points, vtkCellArray* polys, const Face& f, const Polygon2& ring) {
  vtkNew<vtkIdList> ids;
  for (const auto& v : ring.container()) {
    const Point3 p = f.lift(v);
    ids->InsertNextId(points->InsertNextPoint(to_double(p.x()), to_double(p.y()), to_double(p.z())));
  }
  polys->InsertNextCell(ids);
  return ExactArea{CGAL::abs(area(ring)), f.area_scale_sq()}.value();
}

FaceArrays::FaceArrays() {
  face_id->SetName("face_id");
  part->SetName("part");
  mesh_id->SetName("mesh_id");
}

void FaceArrays::add(const Face& f) {
  face_id->InsertNextValue(f.face_id);
  part->InsertNextValue(f.part);
  mesh_id->InsertNextValue(f.mesh_id);
}

}  // namespace sciagraph::detail
