// io/vtk_shadows.cpp — the shadow map as VTK PolyData (see io/vtk.h).
//
// A piece without holes is one polygon cell (its outer ring). A piece with holes is split exactly
// into triangles by a constrained triangulation (convex_cells.h, shared with the view writer
// io/vtk_view.cpp; compiled once in core/convex_cells.cpp). Rings are lifted to doubles in
// interval arithmetic (vtk_write.h, LiftFrame; the chart keeps the face's orientation, so cells
// are counter-clockwise seen from the front).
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

  void add(const Face& f, const detail::LiftFrame& frame, const Polygon2& ring, int light, bool is_lit) {
    if (ring.size() < 3) return;
    const double a = detail::add_lifted_cell(points, polys, frame, ring);
    faces.add(f);
    light_id->InsertNextValue(light);
    lit->InsertNextValue(is_lit ? 1 : 0);
    area->InsertNextValue(a);
  }
};

}  // namespace

void write_shadows_vtp(const std::string& path, const Scene& scene, const std::vector<OcclusionMap>& maps) {
  detail::check_map_faces("write_shadows_vtp", scene, maps);

  Cells c(scene);
  std::vector<Polygon2> parts;
  for (const OcclusionMap& map : maps) {
    for (std::size_t i = 0; i < scene.faces.size(); ++i) {
      const Face& f = scene.faces[i];
      const FaceOcclusion& fs = map.faces[i];
      const detail::LiftFrame frame(f);
      for (int kind = 0; kind < 2; ++kind) {
        for (const PolygonWithHoles2& p : kind == 0 ? fs.exposed : fs.hidden) {
          parts.clear();
          detail::hole_free_cells(p, parts);
          for (const Polygon2& q : parts) c.add(f, frame, q, map.light, kind == 0);
        }
      }
    }
  }

  vtkNew<vtkPolyData> pd;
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
  for (const Light& l : scene.lights) names->InsertNextValue(l.name);
  pd->GetFieldData()->AddArray(names);
  detail::add_attribute_tables(pd, scene);

  sciagraph::detail::write_vtp(path, pd);
}

}  // namespace sciagraph::io
