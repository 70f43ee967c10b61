// io/vtk_write.cpp — see io/vtk_write.h.
#include "io/vtk_write.h"

#include "io/attributes.h"
#include "io/exact_frame.h"
#include "sciagraph/core/error.h"

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkStringArray.h>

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

FaceArrays::FaceArrays(const Scene& scene) : object_of_mesh_(io::attrs::object_indices(scene)) {
  face_id->SetName("face_id");
  part->SetName("part");
  mesh_id->SetName("mesh_id");
  object->SetName("object");
  semantic->SetName("semantic");
}

void FaceArrays::add(const Face& f) {
  face_id->InsertNextValue(f.face_id);
  part->InsertNextValue(f.part);
  mesh_id->InsertNextValue(f.mesh_id);
  object->InsertNextValue(f.mesh_id >= 0 && f.mesh_id < static_cast<int>(object_of_mesh_.size())
                              ? object_of_mesh_[f.mesh_id]
                              : -1);
  semantic->InsertNextValue(f.semantic);
}

void FaceArrays::add_to(vtkPolyData* pd) const {
  vtkCellData* cd = pd->GetCellData();
  for (vtkIntArray* a : {face_id.Get(), part.Get(), mesh_id.Get(), object.Get(), semantic.Get()}) cd->AddArray(a);
}

void add_attribute_tables(vtkPolyData* pd, const Scene& scene) {
  vtkFieldData* fd = pd->GetFieldData();
  const auto strings = [&](const char* name) {
    vtkNew<vtkStringArray> a;
    a->SetName(name);
    fd->AddArray(a);
    return a.Get();
  };
  vtkStringArray* ids = strings("object_ids");
  vtkStringArray* types = strings("object_types");
  vtkStringArray* parents = strings("object_parents");
  for (const Mesh& m : scene.meshes) {
    if (!io::attrs::is_city_object(m)) continue;
    ids->InsertNextValue(m.name);
    types->InsertNextValue(m.object_type);
    std::string p;
    for (const auto& x : m.parents) p += (p.empty() ? "" : ",") + x;
    parents->InsertNextValue(p);
  }
  vtkStringArray* sem = strings("semantic_names");
  for (const auto& s : scene.semantics) sem->InsertNextValue(s);
  vtkNew<vtkDoubleArray> origin;
  origin->SetName("origin");
  for (double x : scene.origin) origin->InsertNextValue(x);
  fd->AddArray(origin);
  vtkStringArray* exact = strings("origin_exact");
  for (double x : scene.origin) exact->InsertNextValue(io::frame::exact_decimal(x));
  strings("crs")->InsertNextValue(scene.crs);
}

}  // namespace sciagraph::detail
