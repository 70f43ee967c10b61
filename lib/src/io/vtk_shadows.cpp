// io/vtk_shadows.cpp — the shadow map as VTK PolyData (see io/vtk.h).
//
// A piece without holes is one polygon cell (its outer ring). A piece with holes is split exactly
// into triangles by a constrained triangulation (convex_cells.h, shared with the view writer
// io/vtk_view.cpp; compiled once in core/convex_cells.cpp). Rings are lifted to doubles in
// interval arithmetic (vtk_write.h, LiftFrame; the chart keeps the face's orientation, so cells
// are counter-clockwise seen from the front).
#include "io/vtk_polydata.h"
#include "io/vtk_write.h"
#include "render/map_checks.h"
#include "sciagraph/io/vtk.h"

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
#include <vtkStringArray.h>

#include <cmath>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace sciagraph::io {

namespace {

struct Cells {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  detail::FaceArrays faces;
  vtkNew<vtkIntArray> light_id, lit;
  vtkNew<vtkDoubleArray> area;

  explicit Cells(const Scene& scene) : faces(scene) {
    points->SetDataTypeToDouble();
    light_id->SetName("light_id");
    lit->SetName("lit");
    area->SetName("area");
  }

  void add(const Face& f, detail::SharedCorners& corners, const Polygon2& ring, int light, bool is_lit) {
    if (ring.size() < 3) return;
    const double a = corners.add(ring);
    faces.add(f);
    light_id->InsertNextValue(light);
    lit->InsertNextValue(is_lit ? 1 : 0);
    area->InsertNextValue(a);
  }
};

}  // namespace

vtkSmartPointer<vtkPolyData> shadows_polydata(const Scene& scene, const std::vector<OcclusionMap>& maps,
                                              const std::vector<Light>& lights) {
  detail::check_map_faces("write_shadows_vtp", scene, maps);
  if (!lights.empty() && lights.size() != maps.size())
    throw std::invalid_argument("write_shadows_vtp: " + std::to_string(lights.size()) + " lights for " +
                                std::to_string(maps.size()) + " maps");

  Cells c(scene);
  std::vector<Polygon2> parts;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const OcclusionMap& map = maps[m];
    // With lights of their own (a study's steps), light_id indexes them (light_names, light_directions).
    const int light = lights.empty() ? map.light : static_cast<int>(m);
    for (std::size_t i = 0; i < scene.faces.size(); ++i) {
      const Face& f = scene.faces[i];
      const FaceOcclusion& fs = map.faces[i];
      const detail::LiftFrame frame(f, true, scene.unit);  // real lengths and areas
      for (int kind = 0; kind < 2; ++kind) {
        for (const PolygonWithHoles2& p : kind == 0 ? fs.exposed : fs.hidden) {
          parts.clear();
          detail::hole_free_cells(p, parts);
          detail::SharedCorners corners(c.points, c.polys, frame);  // the piece's triangles share corners
          for (const Polygon2& q : parts) c.add(f, corners, q, light, kind == 0);
        }
      }
    }
  }

  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(c.points);
  pd->SetPolys(c.polys);
  vtkCellData* cd = pd->GetCellData();
  c.faces.add_to(pd);
  cd->AddArray(c.light_id);
  cd->AddArray(c.lit);
  cd->AddArray(c.area);
  cd->SetActiveScalars("lit");

  vtkNew<vtkStringArray> names;
  names->SetName("light_names");
  for (const Light& l : lights.empty() ? scene.lights : lights) names->InsertNextValue(l.name);
  pd->GetFieldData()->AddArray(names);
  std::vector<const Light*> of_maps;
  for (std::size_t k = 0; k < maps.size(); ++k)
    of_maps.push_back(!lights.empty() ? &lights[k]
                      : maps[k].light >= 0 && maps[k].light < static_cast<int>(scene.lights.size())
                          ? &scene.lights[static_cast<std::size_t>(maps[k].light)]
                          : nullptr);
  detail::add_light_directions(pd, of_maps, scene.unit);
  detail::add_attribute_tables(pd, scene);
  return pd;
}

void write_shadows_vtp(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps,
                       const std::vector<Light>& lights) {
  sciagraph::detail::write_vtp(path, shadows_polydata(scene, maps, lights));
}

}  // namespace sciagraph::io
