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

#include <cmath>
#include <fstream>
#include <vector>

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
  // zlib as before, at level 1: VTK's default (5) was 40 % of writing the .vtp of a one-mesh city
  // of 10,000 boxes (perf); level 1 makes the file about X % larger.
  writer->SetCompressorTypeToZLib();
  writer->SetCompressionLevel(1);
  if (writer->Write() != 1) throw InputError(path, "", "cannot write");
}

using I = CGAL::Interval_nt<false>;

double SharedCorners::add(const Polygon2& ring) {
  const std::size_t n = ring.size();
  std::vector<vtkIdType> ids(n);
  std::vector<const Corner*> c(n);
  for (std::size_t k = 0; k < n; ++k) {
    auto [it, fresh] = corners_.try_emplace(ring[k].id());
    if (fresh) {
      Corner& q = it->second;
      q.u = exact_interval(ring[k], 0);
      q.v = exact_interval(ring[k], 1);
      const std::array<double, 3> p = f_.lift(q.u, q.v);
      q.id = points_->InsertNextPoint(p[0], p[1], p[2]);
    }
    ids[k] = static_cast<vtkIdType>(it->second.id);
    c[k] = &it->second;
  }
  polys_->InsertNextCell(static_cast<vtkIdType>(n), ids.data());
  I twice(0);  // relative to the first vertex: less cancellation far from the origin
  {
    CGAL::Protect_FPU_rounding<true> upward;
    for (std::size_t k = 1; k + 1 < n; ++k)
      twice += (c[k]->u - c[0]->u) * (c[k + 1]->v - c[0]->v) - (c[k + 1]->u - c[0]->u) * (c[k]->v - c[0]->v);
  }
  return std::abs(CGAL::to_double(twice)) / 2 * f_.scale();
}

FaceArrays::FaceArrays(const Scene& scene) : object_of_mesh_(io::attrs::object_indices(scene)) {
  face_id->SetName("face_id");
  part->SetName("part");
  mesh_id->SetName("mesh_id");
  object->SetName("object");
  semantic->SetName("semantic");
  tessellated->SetName("tessellated");
  if (!scene.surfaces.empty())
    for (const Mesh& m : scene.meshes) tessellated_mesh_.push_back(m.surface >= 0);
}

void FaceArrays::add(const Face& f) {
  face_id->InsertNextValue(f.face_id);
  part->InsertNextValue(f.part);
  mesh_id->InsertNextValue(f.mesh_id);
  object->InsertNextValue(f.mesh_id >= 0 && f.mesh_id < static_cast<int>(object_of_mesh_.size())
                              ? object_of_mesh_[f.mesh_id]
                              : -1);
  semantic->InsertNextValue(f.semantic);
  if (!tessellated_mesh_.empty())
    tessellated->InsertNextValue(f.mesh_id >= 0 && f.mesh_id < static_cast<int>(tessellated_mesh_.size())
                                     ? tessellated_mesh_[static_cast<std::size_t>(f.mesh_id)]
                                     : 0);
}

void FaceArrays::add_to(vtkPolyData* pd) const {
  vtkCellData* cd = pd->GetCellData();
  for (vtkIntArray* a : {face_id.Get(), part.Get(), mesh_id.Get(), object.Get(), semantic.Get()}) cd->AddArray(a);
  if (!tessellated_mesh_.empty()) cd->AddArray(tessellated);
}

void add_light_directions(vtkPolyData* pd, const std::vector<const Light*>& lights, double unit) {
  vtkNew<vtkDoubleArray> a;
  a->SetName("light_directions");
  a->SetNumberOfComponents(4);
  for (const Light* l : lights) {
    double t[4] = {0, 0, 0, -1};
    if (l && l->is_sun()) {
      for (int i = 0; i < 3; ++i) t[i] = CGAL::to_double(l->direction[i]);
      t[3] = 0;
    } else if (l) {
      for (int i = 0; i < 3; ++i) t[i] = CGAL::to_double(l->position[i]) * unit;
      t[3] = 1;
    }
    a->InsertNextTuple(t);
  }
  pd->GetFieldData()->AddArray(a);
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
