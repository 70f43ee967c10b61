// City models as scenes (io/load.h) and their attributes in every output: suite city_outputs.
// On the real sample DH_01 (Den Haag, 4 Buildings + 8 BuildingParts, semantics on every solid):
// the loaded scene keeps each face's CityObject, type, parents and semantic and the exact origin;
// summary.json, shadows.vtp (read back with VTK's reader), view.vtp and shadows.svg carry them.
// Scene files naming city files, their keys and errors; GeoJSON footprints' attributes.
#include "sciagraph/core/select.h"
#include "sciagraph/io/cityjson.h"
#include "sciagraph/io/json.h"
#include "sciagraph/io/load.h"
#include "sciagraph/io/svg.h"
#include "sciagraph/io/vtk.h"
#include "sciagraph/render/raster.h"
#include "sciagraph/light/occlusion.h"
#include "sciagraph/view/camera.h"
#include "sciagraph/view/depth_order.h"
#include "sciagraph/view/visibility.h"

#include "io/exact_frame.h"
#include "io/writer_fixtures.h"
#include "support.h"

#include <boost/test/unit_test.hpp>
#include <gmpxx.h>
#include <nlohmann/json.hpp>

#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>
#include <vtkIntArray.h>
#include <vtkPoints.h>
#include <vtkStringArray.h>

#include <fstream>
#include <map>
#include <string>

using namespace sciagraph;

namespace {

const std::string kDir = std::string(SCIAGRAPH_DATA_DIR) + "/cityjson/";
const std::string kDH = kDir + "DH_01_subs.city.json";

// The semantic name of a scene face ("" = none).
std::string semantic_of(const Scene& s, const Face& f) { return f.semantic < 0 ? "" : s.semantics.at(f.semantic); }

// A decimal string as an exact rational.
mpq_class decimal(const std::string& d) {
  const std::size_t dot = d.find('.');
  if (dot == std::string::npos) return mpq_class(mpz_class(d, 10));
  const std::string digits = d.substr(0, dot) + d.substr(dot + 1);
  mpz_class den;
  mpz_ui_pow_ui(den.get_mpz_t(), 10, static_cast<unsigned long>(d.size() - dot - 1));
  mpq_class q(mpz_class(digits, 10), den);
  q.canonicalize();
  return q;
}

// Index of the first face with this semantic whose mesh has this type.
int first_face(const Scene& s, const std::string& semantic, const std::string& type) {
  for (std::size_t i = 0; i < s.faces.size(); ++i)
    if (semantic_of(s, s.faces[i]) == semantic && s.meshes[s.faces[i].mesh_id].object_type == type)
      return static_cast<int>(i);
  return -1;
}

Scene dh_with_sun() {
  Scene s = io::load_input(kDH).scene;
  s.lights.push_back(sun_from_direction({0.4, -0.7, 0.6}));
  return s;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(city_outputs)

BOOST_AUTO_TEST_CASE(exact_decimals) {
  BOOST_CHECK_EQUAL(io::frame::exact_decimal(85000), "85000");
  BOOST_CHECK_EQUAL(io::frame::exact_decimal(-0.5), "-0.5");
  BOOST_CHECK_EQUAL(io::frame::exact_decimal(0), "0");
  BOOST_CHECK_EQUAL(io::frame::exact_decimal(0.1), "0.1000000000000000055511151231257827021181583404541015625");
  BOOST_CHECK_EQUAL(io::frame::exact_decimal(0.001), "0.001000000000000000020816681711721685132943093776702880859375");
  for (double x : {78612.16900000001, 457782.107, -3.451, 1e-300, 2.5e20})
    BOOST_CHECK(decimal(io::frame::exact_decimal(x)) == mpq_class(x));
}

BOOST_AUTO_TEST_CASE(scene_keeps_objects_types_parents_semantics) {
  const io::CityModel m = io::read_cityjson(kDH);
  const Scene s = io::load_input(kDH).scene;
  BOOST_CHECK(s.origin == io::real_origin(m));
  BOOST_CHECK(s.origin[0] > 78000 && s.origin[1] > 457000);  // real coordinates, not 0
  BOOST_CHECK_EQUAL(s.crs, "");  // DH_01 has no referenceSystem
  BOOST_CHECK_EQUAL(s.meshes.size(), 9u);  // the 9 solids: 8 BuildingParts and one Building
  std::map<std::string, int> by_semantic;
  // Faces follow the model's surfaces in order: face_id = surface index (to_meshes, add_mesh).
  for (const Face& f : s.faces) {
    const io::CitySurface& cs = m.surfaces.at(f.face_id);
    const io::CityObjectInfo& o = m.objects.at(cs.object);
    const Mesh& mesh = s.meshes[f.mesh_id];
    BOOST_TEST_CONTEXT("face_id " << f.face_id << " part " << f.part) {
      BOOST_CHECK_EQUAL(mesh.name, o.id);
      BOOST_CHECK_EQUAL(mesh.object_type, o.type);
      BOOST_CHECK(mesh.parents == o.parents);
      BOOST_CHECK_EQUAL(mesh.parents.size(), o.type == "BuildingPart" ? 1u : 0u);
      BOOST_CHECK_EQUAL(semantic_of(s, f), cs.semantic);
    }
    if (f.part == 0) ++by_semantic[semantic_of(s, f)];
  }
  BOOST_CHECK(by_semantic.count("RoofSurface") && by_semantic.count("WallSurface") && by_semantic.count("GroundSurface"));
  // The reader's diagnostics come first, then add_mesh's, which name the surface by its path.
  for (const Diagnostic& d : s.diagnostics)
    BOOST_CHECK_MESSAGE(d.where.rfind(kDH, 0) == 0 || d.where.find("appearance") != std::string::npos ||
                            d.where.empty(),
                        d.where);
  for (const Diagnostic& d : s.diagnostics)
    if (d.what.find("triangulated") != std::string::npos)
      BOOST_CHECK_MESSAGE(d.where.find(": CityObjects[\"") != std::string::npos, d.where);
}

BOOST_AUTO_TEST_CASE(summary_vtp_svg_carry_the_attributes) {
  const Scene s = dh_with_sun();
  const std::vector<OcclusionMap> maps = compute_all_shadows(s);
  test::TempDir tmp("city_outputs");
  io::write_summary_json(tmp.file("summary.json"), s, maps);
  io::write_shadows_vtp(tmp.file("shadows.vtp"), s, maps);
  io::write_shadows_svg(tmp.file("shadows.svg"), s, maps);
  const int roof = first_face(s, "RoofSurface", "BuildingPart");
  BOOST_REQUIRE_GE(roof, 0);
  const Mesh& roof_mesh = s.meshes[s.faces[roof].mesh_id];

  // summary.json: the origin (doubles and exact decimals), the CRS, the source, and per face.
  std::ifstream in(tmp.file("summary.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  for (int k = 0; k < 3; ++k) {
    BOOST_CHECK_EQUAL(j["origin"][k].get<double>(), s.origin[k]);
    BOOST_CHECK(decimal(j["origin_exact"][k].get<std::string>()) == mpq_class(s.origin[k]));
  }
  BOOST_CHECK(j["crs"].is_null());
  BOOST_CHECK(j["sources"] == nlohmann::json::array({kDH}));
  const nlohmann::json& jf = j["faces"][roof];
  BOOST_CHECK_EQUAL(jf["face_id"].get<int>(), s.faces[roof].face_id);
  BOOST_CHECK_EQUAL(jf["semantic"].get<std::string>(), "RoofSurface");
  BOOST_CHECK_EQUAL(jf["object"].get<std::string>(), roof_mesh.name);
  BOOST_CHECK_EQUAL(jf["object_type"].get<std::string>(), "BuildingPart");
  BOOST_CHECK(jf["parents"] == nlohmann::json(roof_mesh.parents));
  for (std::size_t i = 0; i < s.faces.size(); ++i)
    BOOST_CHECK_EQUAL(j["faces"][i]["semantic"].is_null() ? "" : j["faces"][i]["semantic"].get<std::string>(),
                      semantic_of(s, s.faces[i]));

  // shadows.vtp, read back: per cell the object and semantic indices resolve, through the field
  // data tables, to the cell's face's object id and semantic.
  const auto pd = test::read_vtp(tmp.file("shadows.vtp"));
  vtkCellData* cd = pd->GetCellData();
  auto* face_id = vtkIntArray::SafeDownCast(cd->GetArray("face_id"));
  auto* part = vtkIntArray::SafeDownCast(cd->GetArray("part"));
  auto* object = vtkIntArray::SafeDownCast(cd->GetArray("object"));
  auto* semantic = vtkIntArray::SafeDownCast(cd->GetArray("semantic"));
  vtkFieldData* fd = pd->GetFieldData();
  auto* ids = vtkStringArray::SafeDownCast(fd->GetAbstractArray("object_ids"));
  auto* types = vtkStringArray::SafeDownCast(fd->GetAbstractArray("object_types"));
  auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("semantic_names"));
  auto* origin = vtkDoubleArray::SafeDownCast(fd->GetAbstractArray("origin"));
  auto* origin_exact = vtkStringArray::SafeDownCast(fd->GetAbstractArray("origin_exact"));
  BOOST_REQUIRE(face_id && part && object && semantic && ids && types && names && origin && origin_exact);
  BOOST_CHECK_EQUAL(ids->GetNumberOfValues(), 9);
  BOOST_CHECK_EQUAL(names->GetNumberOfValues(), static_cast<vtkIdType>(s.semantics.size()));
  for (int k = 0; k < 3; ++k) {
    BOOST_CHECK_EQUAL(origin->GetValue(k), s.origin[k]);
    BOOST_CHECK_EQUAL(origin_exact->GetValue(k), io::frame::exact_decimal(s.origin[k]));
  }
  std::map<std::pair<int, int>, int> face_of;
  for (std::size_t i = 0; i < s.faces.size(); ++i) face_of[{s.faces[i].face_id, s.faces[i].part}] = static_cast<int>(i);
  int roof_cells = 0;
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c) {
    const Face& f = s.faces.at(face_of.at({face_id->GetValue(c), part->GetValue(c)}));
    const int o = object->GetValue(c), sem = semantic->GetValue(c);
    BOOST_REQUIRE(o >= 0 && o < ids->GetNumberOfValues());
    BOOST_CHECK_EQUAL(ids->GetValue(o), s.meshes[f.mesh_id].name);
    BOOST_CHECK_EQUAL(types->GetValue(o), s.meshes[f.mesh_id].object_type);
    BOOST_CHECK_EQUAL(sem < 0 ? std::string() : std::string(names->GetValue(sem)), semantic_of(s, f));
    roof_cells += &f == &s.faces[roof];
  }
  BOOST_CHECK_GE(roof_cells, 1);

  // shadows.svg: the roof face's group has the classes and data attributes.
  const std::string svg = test::slurp(tmp.file("shadows.svg"));
  const std::string g = test::element(svg, "face-" + std::to_string(roof));
  BOOST_REQUIRE(!g.empty());
  BOOST_CHECK_EQUAL(test::attr(g, "class"), "face semantic-RoofSurface type-BuildingPart");
  BOOST_CHECK_EQUAL(test::attr(g, "data-object"), roof_mesh.name);
  BOOST_CHECK_EQUAL(test::attr(g, "data-object-type"), "BuildingPart");
  BOOST_CHECK_EQUAL(test::attr(g, "data-semantic"), "RoofSurface");
}

// LoadOptions::grid_units: a CityJSON file alone keeps its integer vertices (Scene::unit = the
// transform's scale, Scene::origin = its translation). The scene is the same set of real points,
// and every output of the light pass is in real units: each face's state, occluders and exact
// areas (× unit²) equal those of the scene read in real units, summary.json is the same document
// but for the origin, and the .vtp, SVG and PNG agree up to the doubles' rounding.
BOOST_AUTO_TEST_CASE(grid_units_give_the_same_light_pass_and_outputs) {
  int compared = 0;
  for (const char* name : {"DH_01_subs.city.json", "twobuildings.city.json", "plateau_tokyo_minato_2bldg.city.json",
                           "edge_hole_semantics.city.json"}) {
    BOOST_TEST_CONTEXT(name) {
      const std::string path = kDir + name;
      const io::CityModel model = io::read_cityjson(path);
      io::LoadOptions go;
      go.grid_units = true;
      Scene g = io::load_input(path, go).scene;
      Scene m = io::load_input(path).scene;
      BOOST_CHECK_EQUAL(m.unit, 1.0);
      BOOST_CHECK_EQUAL(g.unit, model.scale[0]);
      for (int k = 0; k < 3; ++k) BOOST_CHECK_EQUAL(g.origin[k], model.translate[k]);
      BOOST_REQUIRE_EQUAL(g.faces.size(), m.faces.size());
      BOOST_CHECK_EQUAL(g.diagnostics.size(), m.diagnostics.size());

      // The same real points, exactly: unit · grid + origin_grid == meter + origin_meter.
      const FT u(g.unit);
      int bad_points = 0, big = 0;
      for (std::size_t i = 0; i < g.faces.size(); ++i) {
        BOOST_REQUIRE_EQUAL(g.faces[i].vertices.size(), m.faces[i].vertices.size());
        for (std::size_t v = 0; v < g.faces[i].vertices.size(); ++v) {
          const Point3& a = g.faces[i].vertices[v];
          const Point3& b = m.faces[i].vertices[v];
          for (int k = 0; k < 3; ++k) {
            bad_points += a[k] * u + FT(g.origin[k]) != b[k] + FT(m.origin[k]);
            big += std::fabs(to_double(a[k])) > 1e4;  // grid coordinates are in file units (mm)
          }
        }
      }
      BOOST_CHECK_EQUAL(bad_points, 0);
      BOOST_CHECK_GT(big, 0);

      for (Scene* s : {&g, &m}) {
        s->lights.push_back(sun_from_direction({0.4, -0.7, 0.6}, "sun0"));
        s->lights.push_back(sun_from_direction({-0.3, 0.2, 0.5}, "sun1"));
      }
      const std::vector<OcclusionMap> gm = compute_all_shadows(g), mm = compute_all_shadows(m);
      const FT u2 = u * u;
      int differ = 0, shadowed = 0;
      for (std::size_t l = 0; l < gm.size(); ++l)
        for (std::size_t i = 0; i < g.faces.size(); ++i) {
          const FaceOcclusion &a = gm[l].faces[i], &b = mm[l].faces[i];
          differ += a.state != b.state || a.occluders != b.occluders || a.exposed.size() != b.exposed.size() ||
                    a.hidden.size() != b.hidden.size() || a.exposed_area.planar * u2 != b.exposed_area.planar ||
                    a.hidden_area.planar * u2 != b.hidden_area.planar ||
                    a.exposed_area.scale_sq != b.exposed_area.scale_sq;
          shadowed += !b.hidden.empty();
        }
      BOOST_CHECK_EQUAL(differ, 0);
      BOOST_CHECK_GT(shadowed, 0);

      // summary.json: the same document but for the origin.
      test::TempDir tmp("city_grid_units");
      io::write_summary_json(tmp.file("g.json"), g, gm);
      io::write_summary_json(tmp.file("m.json"), m, mm);
      nlohmann::json jg = nlohmann::json::parse(test::slurp(tmp.file("g.json")));
      nlohmann::json jm = nlohmann::json::parse(test::slurp(tmp.file("m.json")));
      BOOST_CHECK_EQUAL(jg["origin"][0].get<double>(), model.translate[0]);
      for (auto* j : {&jg, &jm}) {
        j->erase("origin");
        j->erase("origin_exact");
        for (auto& l : (*j)["lights"]) l.erase("stats");  // timings
      }
      BOOST_CHECK(jg == jm);
      BOOST_CHECK(jm["faces"].size() == m.faces.size());

      // shadows.vtp: the same cells; points + origin the same real points up to rounding (the
      // doubles of coordinates below 10^7: 1e-6 is thousands of ulps, a thousandth of a mm).
      io::write_shadows_vtp(tmp.file("g.vtp"), g, gm);
      io::write_shadows_vtp(tmp.file("m.vtp"), m, mm);
      const auto pg = test::read_vtp(tmp.file("g.vtp")), pm = test::read_vtp(tmp.file("m.vtp"));
      BOOST_REQUIRE_EQUAL(pg->GetNumberOfCells(), pm->GetNumberOfCells());
      BOOST_REQUIRE_EQUAL(pg->GetNumberOfPoints(), pm->GetNumberOfPoints());
      double worst = 0, worst_area = 0;
      for (vtkIdType p = 0; p < pg->GetNumberOfPoints(); ++p) {
        double a[3], b[3];
        pg->GetPoints()->GetPoint(p, a);
        pm->GetPoints()->GetPoint(p, b);
        for (int k = 0; k < 3; ++k)
          worst = std::max(worst, std::fabs((a[k] + g.origin[k]) - (b[k] + m.origin[k])));
      }
      auto* ag = vtkDoubleArray::SafeDownCast(pg->GetCellData()->GetArray("area"));
      auto* am = vtkDoubleArray::SafeDownCast(pm->GetCellData()->GetArray("area"));
      BOOST_REQUIRE(ag && am);
      for (vtkIdType c = 0; c < pg->GetNumberOfCells(); ++c)
        worst_area = std::max(worst_area, std::fabs(ag->GetValue(c) - am->GetValue(c)) / (1 + std::fabs(am->GetValue(c))));
      BOOST_CHECK_LT(worst, 1e-6);
      // Cell areas in interval arithmetic from chart coordinates up to ~10^3 m (10^6 mm on the
      // grid): products near 10^6 m² carry ~10^-10 m² of rounding, so 1e-9 (absolute below 1 m²).
      BOOST_CHECK_LT(worst_area, 1e-9);

      // shadows.svg: the same scale bar (real units), pixels per real unit, and drawing to the
      // printed precision; the PNG the same pixels.
      io::SvgOptions so;
      io::write_shadows_svg(tmp.file("g.svg"), g, gm, so);
      io::write_shadows_svg(tmp.file("m.svg"), m, mm, so);
      const std::string sg = test::slurp(tmp.file("g.svg")), sm = test::slurp(tmp.file("m.svg"));
      BOOST_CHECK_EQUAL(test::attr(test::element(sg, "scale-bar"), "data-length"),
                        test::attr(test::element(sm, "scale-bar"), "data-length"));
      BOOST_CHECK_CLOSE(std::stod(test::attr(sg.substr(sg.find("<svg")), "data-scale")),
                        std::stod(test::attr(sm.substr(sm.find("<svg")), "data-scale")), 1e-6);
      const std::vector<std::string> dg = test::all_matches(sg, " d=\"([^\"]*)\""), dm = test::all_matches(sm, " d=\"([^\"]*)\"");
      BOOST_REQUIRE_EQUAL(dg.size(), dm.size());
      double worst_px = 0;
      for (std::size_t k = 0; k < dg.size(); ++k) {
        const auto a = test::path_points(dg[k]), b = test::path_points(dm[k]);
        BOOST_REQUIRE_EQUAL(a.size(), b.size());
        for (std::size_t q = 0; q < a.size(); ++q)
          worst_px = std::max({worst_px, std::fabs(a[q][0] - b[q][0]), std::fabs(a[q][1] - b[q][1])});
      }
      BOOST_CHECK_LE(worst_px, 0.0011);  // printed at 3 decimals: one unit in the last place
      RasterOptions ro;
      ro.width = 300;
      const Image ig = rasterize_shadows(g, gm, ro), im = rasterize_shadows(m, mm, ro);
      BOOST_CHECK_EQUAL(ig.width, im.width);
      BOOST_CHECK_EQUAL(ig.height, im.height);
      BOOST_CHECK(ig.rgb == im.rgb);
      ++compared;
    }
  }
  BOOST_CHECK_EQUAL(compared, 4);

  // Not taken: a non-uniform scale (edge_composite_solid: 0.5, 0.5, 0.25), no transform
  // (Helsinki), and a scene file's entries.
  io::LoadOptions go;
  go.grid_units = true;
  BOOST_CHECK_EQUAL(io::load_input(kDir + "edge_composite_solid.city.json", go).scene.unit, 1.0);
  BOOST_CHECK_EQUAL(io::load_input(kDir + "helsinki_88bldg_lod1_lod2.city.json", go).scene.unit, 1.0);
}

BOOST_AUTO_TEST_CASE(view_vtp_and_svg_carry_the_attributes) {
  const Scene s = dh_with_sun();
  const Camera cam = make_camera(camera_preset("plan", s, 400, 300), &s);
  const VisibleMap vm = compute_visibility(s, cam);
  test::TempDir tmp("city_view");
  io::write_view_vtp(tmp.file("view.vtp"), s, vm);
  io::write_view_svg(tmp.file("view.svg"), s, cam, vm);
  const auto pd = test::read_vtp(tmp.file("view.vtp"));
  auto* semantic = vtkIntArray::SafeDownCast(pd->GetCellData()->GetArray("semantic"));
  auto* names = vtkStringArray::SafeDownCast(pd->GetFieldData()->GetAbstractArray("semantic_names"));
  BOOST_REQUIRE(semantic && names && pd->GetNumberOfCells() > 0);
  int roofs = 0;  // seen from above, the visible cells are roofs (and a few walls edge-on: none)
  for (vtkIdType c = 0; c < pd->GetNumberOfCells(); ++c)
    roofs += semantic->GetValue(c) >= 0 && names->GetValue(semantic->GetValue(c)) == "RoofSurface";
  BOOST_CHECK_GT(roofs, 0);
  const std::string svg = test::slurp(tmp.file("view.svg"));
  BOOST_CHECK(svg.find("class=\"face semantic-RoofSurface type-BuildingPart\"") != std::string::npos);
  BOOST_CHECK(svg.find("data-semantic=\"RoofSurface\"") != std::string::npos);
}

// depth_order.json's nodes carry the same attributes as summary.json's faces (issue: real city
// models — "carried into every output"): each node's object, type and semantic are its face's.
BOOST_AUTO_TEST_CASE(depth_order_json_carries_the_attributes) {
  const Scene s = dh_with_sun();
  const Camera cam = make_camera(camera_preset("oblique", s, 400, 300), &s);
  const VisibleMap vm = compute_visibility(s, cam);
  const DepthOrder order = depth_order(s, cam, vm.from_eye);
  test::TempDir tmp("city_depth");
  io::write_depth_order_json(tmp.file("depth_order.json"), s, order, vm.shadows);
  std::ifstream in(tmp.file("depth_order.json"));
  const auto d = nlohmann::json::parse(in);
  const auto& nodes = d["depth_order"]["nodes"];
  BOOST_REQUIRE_GT(nodes.size(), 0u);
  int roofs = 0, walls = 0;
  for (const auto& n : nodes) {
    const Face& f = s.faces.at(n["face"].get<std::size_t>());
    const Mesh& m = s.meshes[f.mesh_id];
    BOOST_CHECK_EQUAL(n["object"].get<std::string>(), m.name);
    BOOST_CHECK_EQUAL(n["object_type"].get<std::string>(), m.object_type);
    BOOST_CHECK_EQUAL(n["semantic"].get<std::string>(), semantic_of(s, f));
    roofs += n["semantic"] == "RoofSurface";
    walls += n["semantic"] == "WallSurface";
  }
  BOOST_CHECK_GT(roofs, 0);  // an oblique view sees roofs and walls
  BOOST_CHECK_GT(walls, 0);
}

// The 3DBAG tile's closed buildings that bound no volume (Solid::encloses, core/shells.h): nine,
// each reported, each taken as open by the light pass. The roof triangle where `sciagraph bench`'s
// default sample points found the map lit and the oracle in shadow (input face 5753 part 40, by
// the top of wall 3722 of the same self-intersecting building, solid 114; 2026-12-18): now in part
// hidden, by that wall among others, and every face of that solid agrees with the oracle.
BOOST_AUTO_TEST_CASE(tudelft_3dbag_solids_that_bound_no_volume_are_open) {
  Scene s = io::load_input(kDir + "3dbag_tudelft_tile5910_lod22.city.json").scene;
  std::vector<int> open;
  for (std::size_t k = 0; k < s.solids.size(); ++k)
    if ((s.solids[k].closed || s.solids[k].capped) && !s.solids[k].encloses) open.push_back(static_cast<int>(k));
  // Solid 412 is a flat capped sheet (zero volume), open without a report (core/solids.cpp).
  BOOST_CHECK(open == (std::vector<int>{108, 109, 114, 117, 141, 154, 155, 333, 334, 412}));
  BOOST_CHECK(s.solids[412].capped && !s.solids[412].closed);
  int reported = 0, inward = 0;
  for (const Diagnostic& d : s.diagnostics) {
    reported += d.what.find("closed solid ") == 0 && d.what.find("taken as open") != std::string::npos;
    inward += d.what.find("encloses no positive volume") != std::string::npos;
  }
  BOOST_CHECK_EQUAL(reported, 9);
  BOOST_CHECK_EQUAL(inward, 4);
  s.lights = {sun_from_direction({0.4, -0.7, 0.6})};
  int roof = -1, wall = -1;
  OcclusionOptions opt;
  opt.jobs = 1;
  opt.receivers.assign(s.faces.size(), 0);
  for (int j = 0; j < static_cast<int>(s.faces.size()); ++j) {
    if (s.faces[j].solid == 114) opt.receivers[j] = 1;
    if (s.faces[j].face_id == 5753 && s.faces[j].part == 40) roof = j;
    if (s.faces[j].face_id == 3722) wall = j;
  }
  BOOST_REQUIRE(roof >= 0 && wall >= 0);
  BOOST_CHECK_EQUAL(s.faces[roof].solid, 114);
  BOOST_CHECK_EQUAL(s.faces[wall].solid, 114);
  const OcclusionMap map = compute_shadows(s, 0, opt);
  const FaceOcclusion& r = map.faces[roof];
  BOOST_CHECK(CGAL::is_positive(r.hidden_area.planar));
  BOOST_CHECK(std::find(r.occluders.begin(), r.occluders.end(), wall) != r.occluders.end());
  const test::CheckCounts c = test::check_map(s, map, 2, 5);
  BOOST_TEST_MESSAGE("3DBAG solid 114: " << c.points << " oracle points, " << c.disagreements << " disagreements");
  BOOST_CHECK_GT(c.points, 5000);
}

BOOST_AUTO_TEST_CASE(receivers_by_attributes_on_a_real_sample) {
  Scene s = dh_with_sun();
  const std::vector<char> roofs =
      select_faces(s, parse_face_selectors("semantic:RoofSurface", "--receivers"), "--receivers");
  OcclusionOptions opt;
  opt.receivers = roofs;
  const OcclusionMap part = compute_shadows(s, 0, opt);
  const OcclusionMap full = compute_shadows(s, 0);
  for (std::size_t i = 0; i < s.faces.size(); ++i) {
    const bool roof = semantic_of(s, s.faces[i]) == "RoofSurface";
    BOOST_CHECK_EQUAL(roofs[i] != 0, roof);
    BOOST_CHECK_EQUAL(part.faces[i].state == FaceState::Skipped, !roof);
    if (roof) BOOST_CHECK(part.faces[i].hidden_area == full.faces[i].hidden_area);
  }
  test::TempDir tmp("city_receivers");
  io::write_summary_json(tmp.file("summary.json"), s, {part});
  std::ifstream in(tmp.file("summary.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  const int wall = first_face(s, "WallSurface", "BuildingPart");
  BOOST_REQUIRE_GE(wall, 0);
  BOOST_CHECK_EQUAL(j["faces"][wall]["per_light"][0]["state"].get<std::string>(), "skipped");
}

BOOST_AUTO_TEST_CASE(footprints_attributes_and_origin) {
  const Scene s = io::load_input(kDir + "edge_footprints.geojson").scene;
  BOOST_CHECK(s.origin == (Vec3d{85000, 446000, 0}));
  BOOST_CHECK_EQUAL(s.crs, "urn:ogc:def:crs:EPSG::28992");
  BOOST_REQUIRE_EQUAL(s.meshes.size(), 4u);  // court, 17, shed, ground
  BOOST_CHECK_EQUAL(s.meshes[0].name, "court");
  BOOST_CHECK_EQUAL(s.meshes[0].object_type, "Footprint");
  BOOST_CHECK_EQUAL(s.meshes[3].name, "ground");
  BOOST_CHECK_EQUAL(s.meshes[3].object_type, "Ground");
  for (const Face& f : s.faces) {
    const bool ground = f.mesh_id == 3;
    const std::string sem = semantic_of(s, f);
    if (ground) BOOST_CHECK_EQUAL(sem, "");
    else if (CGAL::is_zero(f.normal.z())) BOOST_CHECK_EQUAL(sem, "WallSurface");
    else BOOST_CHECK_EQUAL(sem, CGAL::is_positive(f.normal.z()) ? "RoofSurface" : "GroundSurface");
  }
}

BOOST_AUTO_TEST_CASE(scene_files_name_city_files) {
  // A CityJSON and a GeoJSON file in one scene: the first sets the origin, the second is placed
  // relative to it; a different CRS is reported.
  const std::string text = R"({"meshes": [
      {"file": "edge_hole_semantics.city.json", "lod": "2", "material": {"kr": 0.5}},
      {"file": "edge_footprints.geojson", "height": "height", "ground_plane": false}]})";
  const io::SceneFile sf = io::parse_scene(text, "s.json", kDir);
  const io::CityModel m = io::read_cityjson(kDir + "edge_hole_semantics.city.json");
  BOOST_CHECK(sf.scene.origin == io::real_origin(m));
  BOOST_CHECK_EQUAL(sf.scene.crs, m.crs);
  BOOST_CHECK_EQUAL(sf.scene.meshes[0].material.kr, 0.5);
  BOOST_CHECK_EQUAL(sf.scene.meshes.size(), 4u);  // roofs + 3 footprints, no ground
  bool crs_note = false;
  for (const Diagnostic& d : sf.scene.diagnostics) crs_note |= d.what.find("differs from the scene's") != std::string::npos;
  BOOST_CHECK(crs_note);
  // The footprints: real = scene + origin. A footprint corner (85000.5, 446000.25) of "court".
  const Mesh& court = sf.scene.meshes[1];
  bool found = false;
  for (const Point3& p : court.vertices)
    found |= p.x() + FT(sf.scene.origin[0]) == exact(85000.5) && p.y() + FT(sf.scene.origin[1]) == exact(446000.25);
  BOOST_CHECK(found);

  // A quarter turn composes exactly: every vertex is the turned one.
  const io::SceneFile turned = io::parse_scene(
      R"({"meshes": [{"file": "edge_hole_semantics.city.json", "transform": {"rotate_z_deg": 90}}]})", "t.json", kDir);
  const io::SceneFile plain = io::parse_scene(R"({"meshes": [{"file": "edge_hole_semantics.city.json"}]})", "p.json", kDir);
  const auto& a = plain.scene.meshes[0].vertices;
  const auto& b = turned.scene.meshes[0].vertices;
  BOOST_REQUIRE_EQUAL(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) BOOST_CHECK(b[k] == Point3(-a[k].y(), a[k].x(), a[k].z()));

  const auto error = [&](const std::string& t) -> std::string {
    try {
      io::parse_scene(t, "e.json", kDir);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  };
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"file": "cube.json", "height": "h"}]})"),
                    "e.json: meshes[0].height: only for a GeoJSON file (this entry names a CityJSON file)");
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"vertices": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,2]], "lod": 2}]})"),
                    "e.json: meshes[0].lod: only for a CityJSON file");
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"file": "cube.json", "name": "x"}]})"),
                    "e.json: meshes[0].name: not for a CityJSON file (its meshes are named by their object ids)");
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"file": "cube.json", "lodd": 2}]})").find("meshes[0].lodd: unknown key"), 8u);
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"file": "cube.json", "lod": "3"}]})"),
                    kDir + "cube.json: no surface to add to the scene: no CityObject has a surface geometry with LoD 3 "
                           "(option lod)");
  BOOST_CHECK_EQUAL(error(R"({"meshes": [{"file": "cube.json", "lod": "x"}]})"),
                    kDir + "cube.json: option lod: LoD \"x\" is not a number");
}

BOOST_AUTO_TEST_CASE(lod_option_picks_the_geometry) {
  // Helsinki: LoD 1 and LoD 2 solids per building; the default is the highest.
  const std::string h = kDir + "helsinki_88bldg_lod1_lod2.city.json";
  io::LoadOptions one;
  one.lod = "1";
  const Scene s1 = io::load_input(h, one).scene;
  const Scene s2 = io::load_input(h).scene;
  BOOST_CHECK_EQUAL(s1.meshes.size(), 87u);  // one building's lower LoD is 1.2, not 1
  BOOST_CHECK_EQUAL(s2.meshes.size(), 88u);
  BOOST_CHECK_LT(s1.input_faces, s2.input_faces);
  BOOST_CHECK(s1.semantics.empty());  // the LoD1 solids have no semantics
  BOOST_CHECK(!s2.semantics.empty());
}

BOOST_AUTO_TEST_SUITE_END()
