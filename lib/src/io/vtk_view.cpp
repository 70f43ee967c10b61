// io/vtk_view.cpp — the visible regions as VTK PolyData (see io/vtk.h).
//
// Each region's chart polygon is split into hole-free cells (core/convex_cells.h, the decomposition of
// io/vtk_shadows.cpp), every ring lifted to doubles in interval arithmetic (vtk_write.h, LiftFrame).
#include "io/vtk_polydata.h"
#include "io/vtk_write.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/io/json.h"

#include "sciagraph/core/error.h"

#include "sciagraph/core/convex_cells.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkStringArray.h>

#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sciagraph::io {

vtkSmartPointer<vtkPolyData> view_polydata(const Scene& scene, const VisibleMap& map) {
  const int nf = static_cast<int>(scene.faces.size());
  const std::size_t nl = map.shadows.size();
  for (std::size_t k = 0; k < map.regions.size() + map.overlays.size(); ++k) {
    const VisibleRegion& r = k < map.regions.size() ? map.regions[k] : map.overlays[k - map.regions.size()];
    if (r.face < 0 || r.face >= nf)
      throw std::invalid_argument("write_view_vtp: region " + std::to_string(k) + " names face " +
                                  std::to_string(r.face) + ", the scene has " + std::to_string(nf));
    if (r.lit.size() != nl)
      throw std::invalid_argument("write_view_vtp: region " + std::to_string(k) + " has " +
                                  std::to_string(r.lit.size()) + " lit flags for " + std::to_string(nl) +
                                  " light maps");
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  detail::FaceArrays faces(scene);
  vtkNew<vtkIntArray> lit;
  vtkNew<vtkDoubleArray> visible_area;
  lit->SetName("lit");
  visible_area->SetName("visible_area");
  std::vector<vtkSmartPointer<vtkIntArray>> lit_l(nl);
  for (std::size_t l = 0; l < nl; ++l) {
    lit_l[l] = vtkSmartPointer<vtkIntArray>::New();
    lit_l[l]->SetName(("lit_" + std::to_string(l)).c_str());
  }

  // Overlays (the visible parts of transparent faces, drawn over what lies behind them) follow the
  // regions, marked by the cell data `overlay` = 1 and their `kp`.
  vtkNew<vtkIntArray> overlay;
  overlay->SetName("overlay");
  vtkNew<vtkDoubleArray> kp;
  kp->SetName("kp");
  std::vector<Polygon2> cells;
  const std::vector<VisibleRegion>* lists[2] = {&map.regions, &map.overlays};
  for (int li = 0; li < 2; ++li)
  for (const VisibleRegion& r : *lists[li]) {
    const Face& f = scene.faces[r.face];
    const detail::LiftFrame frame(f, true, scene.unit);
    cells.clear();
    detail::hole_free_cells(r.chart, cells);
    detail::SharedCorners corners(points, polys, frame);
    for (const Polygon2& ring : cells) {
      if (ring.size() < 3) continue;
      const double a = corners.add(ring);
      faces.add(f);
      for (std::size_t l = 0; l < nl; ++l) lit_l[l]->InsertNextValue(r.lit[l] ? 1 : 0);
      if (nl > 0) lit->InsertNextValue(r.lit[0] ? 1 : 0);
      visible_area->InsertNextValue(a);
      overlay->InsertNextValue(li);
      kp->InsertNextValue(scene.material_of(f).kp);
    }
  }

  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  vtkCellData* cd = pd->GetCellData();
  faces.add_to(pd);
  if (nl > 0) cd->AddArray(lit);
  for (auto& a : lit_l) cd->AddArray(a);
  cd->AddArray(visible_area);
  if (!map.overlays.empty()) {
    cd->AddArray(overlay);
    cd->AddArray(kp);
  }
  cd->SetActiveScalars(nl > 0 ? "lit" : "face_id");

  vtkNew<vtkStringArray> names;
  names->SetName("light_names");
  for (const OcclusionMap& m : map.shadows)
    names->InsertNextValue(m.light >= 0 && m.light < static_cast<int>(scene.lights.size())
                               ? scene.lights[m.light].name
                               : "light " + std::to_string(m.light));
  pd->GetFieldData()->AddArray(names);
  std::vector<const Light*> of_maps;
  for (const OcclusionMap& m : map.shadows)
    of_maps.push_back(m.light >= 0 && m.light < static_cast<int>(scene.lights.size())
                          ? &scene.lights[static_cast<std::size_t>(m.light)]
                          : nullptr);
  detail::add_light_directions(pd, of_maps, scene.unit);
  detail::add_attribute_tables(pd, scene);
  return pd;
}

void write_view_vtp(const std::string& path, const Scene& scene, const VisibleMap& map) {
  sciagraph::detail::write_vtp(path, view_polydata(scene, map));
}

}  // namespace sciagraph::io
