// io/vtk_sun_hours.cpp — sun_hours.vtp and the .pvd time series of a sun study (io/sun_hours.h).
//
// Each region of each receiver becomes hole-free cells (convex_cells.h, as the shadow map's
// pieces), lifted to doubles in interval arithmetic (vtk_write.h). The .pvd is ParaView's
// collection format: one <DataSet timestep="hours" file="…"/> per step.
#include "io/vtk_polydata.h"
#include "io/vtk_write.h"
#include "sciagraph/io/sun_hours.h"

#include "sciagraph/core/convex_cells.h"
#include "sciagraph/core/error.h"
#include "sciagraph/io/xml.h"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

#include <cmath>
#include <fstream>

namespace sciagraph::io {

SunHoursVtpExtras sun_hours_extras(const study::Study& study, const std::vector<study::Step>& steps) {
  SunHoursVtpExtras e;
  for (const study::Step& s : steps)
    if (!s.skipped) e.sun_path.push_back(s.direction);
  e.north_deg = study.site.north_deg;
  return e;
}

vtkSmartPointer<vtkPolyData> sun_hours_polydata(const Scene& scene, const study::SunHoursMap& map,
                                                const SunHoursVtpExtras& extras) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polys;
  detail::FaceArrays faces(scene);
  vtkNew<vtkDoubleArray> hours, area;
  hours->SetName("sun_hours");
  area->SetName("area");
  vtkNew<vtkIntArray> seconds, region;
  seconds->SetName("sun_seconds");
  region->SetName("region");
  std::vector<Polygon2> parts;
  for (std::size_t f = 0; f < map.faces.size() && f < scene.faces.size(); ++f) {
    const study::FaceSunHours& h = map.faces[f];
    if (!h.computed) continue;
    const Face& face = scene.faces[f];
    const detail::LiftFrame frame(face);
    // Totals only: the whole face in its mean (region -1, sun_seconds rounded).
    const std::vector<study::HoursRegion> whole =
        h.has_regions ? std::vector<study::HoursRegion>{}
                      : std::vector<study::HoursRegion>{{face.region(), std::llround(to_double(h.mean_seconds)), h.area}};
    const std::vector<study::HoursRegion>& regions = h.has_regions ? h.regions : whole;
    for (std::size_t k = 0; k < regions.size(); ++k) {
      const study::HoursRegion& r = regions[k];
      const double hr = h.has_regions ? static_cast<double>(r.seconds) / 3600.0 : to_double(h.mean_seconds) / 3600.0;
      parts.clear();
      detail::hole_free_cells(r.polygon, parts);
      detail::SharedCorners corners(points, polys, frame);
      for (const Polygon2& q : parts) {
        if (q.size() < 3) continue;
        area->InsertNextValue(corners.add(q));
        faces.add(face);
        hours->InsertNextValue(hr);
        seconds->InsertNextValue(static_cast<int>(r.seconds));
        region->InsertNextValue(h.has_regions ? static_cast<int>(k) : -1);
      }
    }
  }
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  pd->SetPoints(points);
  pd->SetPolys(polys);
  faces.add_to(pd);
  vtkCellData* cd = pd->GetCellData();
  cd->AddArray(hours);
  cd->AddArray(seconds);
  cd->AddArray(region);
  cd->AddArray(area);
  cd->SetActiveScalars("sun_hours");
  vtkNew<vtkDoubleArray> lit;
  lit->SetName("lit_hours");
  lit->InsertNextValue(static_cast<double>(map.lit_seconds) / 3600.0);
  pd->GetFieldData()->AddArray(lit);
  if (!extras.sun_path.empty()) {
    vtkNew<vtkDoubleArray> path;
    path->SetName("sun_path");
    path->SetNumberOfComponents(3);
    for (const auto& d : extras.sun_path) path->InsertNextTuple(d.data());
    pd->GetFieldData()->AddArray(path);
  }
  if (!std::isnan(extras.north_deg)) {
    vtkNew<vtkDoubleArray> north;
    north->SetName("north_deg");
    north->InsertNextValue(extras.north_deg);
    pd->GetFieldData()->AddArray(north);
  }
  detail::add_attribute_tables(pd, scene);
  return pd;
}

void write_sun_hours_vtp(const std::string& path, const Scene& scene, const study::SunHoursMap& map,
                         const SunHoursVtpExtras& extras) {
  detail::write_vtp(path, sun_hours_polydata(scene, map, extras));
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& entries) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "", "cannot write");
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
         "  <Collection>\n";
  char buf[64];
  for (const auto& [t, file] : entries) {
    std::snprintf(buf, sizeof buf, "%.6f", t);
    out << "    <DataSet timestep=\"" << buf << "\" group=\"\" part=\"0\" file=\"" << xml_escape(file) << "\"/>\n";
  }
  out << "  </Collection>\n</VTKFile>\n";
  if (!out) throw InputError(path, "", "cannot write");
}

}  // namespace sciagraph::io
