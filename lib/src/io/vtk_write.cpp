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

// Measured (perf, .vtp of a one-mesh city of 10,000 boxes): Face::lift and the exact chart area
// per cell built lazy constructions only to convert them to doubles — 40 % of the writer. The
// same enclosures in interval arithmetic, without the construction DAG.
// The intervals are the tightest around the exact values (the plane's, the points'), not the
// lazy approximations: those are tighter or wider depending on what forced the exact value
// before (a light pass does for the faces' planes, a merge of shards' partial maps does not), and
// the same exact map must give the same doubles (sun_hours.vtp of a merge and of one run).
// Every interval operation runs with the FPU rounding toward +∞ that Interval_nt<false> assumes
// (Protect_FPU_rounding); the doubles are taken from the intervals after it, rounding to nearest.
LiftFrame::LiftFrame(const Face& f, bool tight, double unit) : axis_(f.axis), ua_(f.ua), ub_(f.ub), unit_(unit) {
  // The tightest intervals around the plane's exact coefficients. When each approximation is
  // one double it is that exact value, and the plane is not evaluated (perf, the .vtp of a
  // one-mesh OBJ city of 10,000 boxes: evaluating every face's plane was 17 % of the writer).
  const auto& ap = CGAL::approx(f.plane);
  if (!tight || (ap.a().is_point() && ap.b().is_point() && ap.c().is_point() && ap.d().is_point())) {
    a_[0] = ap.a();
    a_[1] = ap.b();
    a_[2] = ap.c();
    d_ = ap.d();
  } else {
    const auto& pl = CGAL::exact(f.plane);
    a_[0] = CGAL::to_interval(pl.a());
    a_[1] = CGAL::to_interval(pl.b());
    a_[2] = CGAL::to_interval(pl.c());
    d_ = CGAL::to_interval(pl.d());
  }
  scale_ = std::sqrt(CGAL::to_double(f.area_scale_sq())) * unit * unit;  // an exact leaf: the tightest interval
}

namespace {

using I = CGAL::Interval_nt<false>;

/// Coordinate i of p as the tightest interval around its exact value (see LiftFrame's comment).
/// A lazy approximation that is a single double is that value (it encloses the exact one): a
/// scene vertex's chart coordinate, read as a double, is not evaluated exactly. Otherwise the
/// exact value is evaluated, which replaces the approximation by the tightest interval around it
/// (CGAL's Lazy_rep::set_at), and that interval is read back: converting the rational again
/// through MPFR was a third of SharedCorners::add (perf, the .vtp of a one-mesh OBJ city of
/// 10,000 boxes).
I exact_interval(const Point2& p, int i) {
  const I a = i == 0 ? CGAL::approx(p).x() : CGAL::approx(p).y();
  if (a.is_point()) return a;
  CGAL::exact(p);  // the point, not p.x(): no lazy node per coordinate
  return i == 0 ? CGAL::approx(p).x() : CGAL::approx(p).y();
}

}  // namespace

std::array<double, 3> LiftFrame::lift(const Point2& p) const { return lift(exact_interval(p, 0), exact_interval(p, 1)); }

std::array<double, 3> LiftFrame::lift(const I& u, const I& v) const {
  I x[3];
  x[ua_] = u;
  x[ub_] = v;
  {
    CGAL::Protect_FPU_rounding<true> upward;
    x[axis_] = -(a_[ua_] * u + a_[ub_] * v + d_) / a_[axis_];
    if (unit_ != 1)
      for (I& c : x) c *= unit_;
  }
  // + 0.0: an exact 0 comes out as -0.0 or 0.0 depending on the signs of the terms' intervals
  // (the plane z = 0: -(0·u + 0·v + 0)/c); -0.0 + 0.0 is 0.0.
  return {CGAL::to_double(x[0]) + 0.0, CGAL::to_double(x[1]) + 0.0, CGAL::to_double(x[2]) + 0.0};
}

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
