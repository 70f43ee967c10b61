// kernel.h and scene.h: exact conversion, rational strings, exact areas, charts, topology.
#include "support.h"

#include "sciagraph/core/generate.h"
#include "sciagraph/core/polygons.h"
#include "core/shells.h"

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include <gmpxx.h>

using namespace sciagraph;
using namespace sciagraph::test;

BOOST_AUTO_TEST_SUITE(kernel)

BOOST_AUTO_TEST_CASE(doubles_convert_exactly) {
  BOOST_CHECK_EQUAL(rational_string(exact(0.1)), "3602879701896397/36028797018963968");
  BOOST_CHECK_EQUAL(rational_string(exact(-2.5)), "-5/2");
  BOOST_CHECK_EQUAL(rational_string(FT(1) / 3), "1/3");
  BOOST_CHECK_EQUAL(rational_string(exact(1e7)), "10000000");
  BOOST_CHECK_THROW(exact(std::nan("")), std::invalid_argument);
  BOOST_CHECK_THROW(exact(INFINITY), std::invalid_argument);
  BOOST_CHECK(exact(0.1) + exact(0.2) != exact(0.3));  // exact, so the classic double identity fails
}

BOOST_AUTO_TEST_CASE(exact_area_strings) {
  BOOST_CHECK_EQUAL((ExactArea{FT(2), FT(25) / 16}).exact_string(), "5/2");
  BOOST_CHECK_EQUAL((ExactArea{FT(2), FT(5) / 4}).exact_string(), "2*sqrt(5/4)");
  BOOST_CHECK_EQUAL((ExactArea{FT(0), FT(2)}).exact_string(), "0");
  BOOST_CHECK_EQUAL((ExactArea{FT(7) / 4, FT(1)}).exact_string(), "7/4");
  BOOST_CHECK_CLOSE((ExactArea{FT(2), FT(5) / 4}).value(), std::sqrt(5.0), 1e-13);
}

BOOST_AUTO_TEST_CASE(area_of_polygon_with_hole) {
  Point2 outer[] = {{0, 0}, {4, 0}, {4, 4}, {0, 4}};
  Point2 hole[] = {{1, 1}, {1, 2}, {2, 2}, {2, 1}};  // clockwise
  PolygonWithHoles2 p(Polygon2(outer, outer + 4));
  p.add_hole(Polygon2(hole, hole + 4));
  BOOST_CHECK(area(p) == 15);
  BOOST_CHECK(area(std::vector<PolygonWithHoles2>{p, p}) == 30);
}

// exact_area_of and the faces' Newell normals sum products of doubles in 128-bit integers when
// the coordinates are known doubles (core/dyadic.h), and in rationals otherwise. Both must give
// the rational sum computed here from the exact coordinates: rings of up to 150 vertices (the
// integer sums are flushed every 64 edges; Newell's integers serve up to 32), coordinates whose
// bits spread over 30 to 80 bits (beyond 60 the rationals take over), negative and zero ones, and
// constructed vertices (thirds: not doubles) among double ones.
namespace {

mpq_class twice_area_here(const Polygon2& p) {
  mpq_class s;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = CGAL::exact(p[static_cast<int>(i)]);
    const auto& b = CGAL::exact(p[static_cast<int>((i + 1) % p.size())]);
    s += a.x() * b.y() - b.x() * a.y();
  }
  return s;
}

}  // namespace

BOOST_AUTO_TEST_CASE(sums_of_double_products_are_the_rational_sums) {
  std::mt19937_64 rng(17);
  int cases = 0, with_thirds = 0;
  for (int n : {3, 4, 5, 31, 32, 33, 63, 64, 65, 129, 150})
    for (double offset : {0.0, -3.0, 1e5, -7.3e6})
      for (int grid : {0, 20, 30, 52, 60})
        for (int thirds = 0; thirds < 2; ++thirds) {
          // A regular n-gon of radius 1000 around (offset, -offset/2), rounded to a grid of 2^-grid
          // (0: full doubles), in the ground's chart.
          std::vector<Point2> pts;
          const double phase = std::uniform_real_distribution<double>(0, 1)(rng);
          for (int k = 0; k < n; ++k) {
            const double t = 2 * M_PI * (k + phase) / n;
            double x = offset + 1000 * std::cos(t), y = -offset / 2 + 1000 * std::sin(t);
            if (grid > 0) {
              x = std::ldexp(std::nearbyint(std::ldexp(x, grid)), -grid);
              y = std::ldexp(std::nearbyint(std::ldexp(y, grid)), -grid);
            }
            if (thirds && k % 3 == 1) pts.emplace_back(FT(x) * 3 / 3 + FT(1) / 3 - FT(1) / 3, FT(y) / 3 * 3);
            else if (thirds && k % 7 == 2) pts.emplace_back(FT(x) + FT(1) / 3, FT(y));  // off the grid: a crossing point
            else pts.emplace_back(x, y);
          }
          const Polygon2 ring(pts.begin(), pts.end());
          const ExactArea a = exact_area_of({PolygonWithHoles2(ring)}, FT(1));
          BOOST_CHECK(CGAL::exact(a.planar) == mpq_class(twice_area_here(ring) / 2));
          ++cases;
          with_thirds += thirds;
        }
  BOOST_CHECK_EQUAL(cases, 440);
  BOOST_CHECK_EQUAL(with_thirds, 220);
}

BOOST_AUTO_TEST_CASE(newell_normals_of_double_vertices_are_the_rational_sums) {
  int faces = 0;
  for (int n : {3, 4, 17, 32, 33, 60})
    for (double offset : {0.0, 1e5, -7.3e6})
      for (int grid : {10, 20, 26, -1}) {
        // A planar n-gon on z = x/2 + y/4 + 3 (exact in doubles on these grids), tilted so that
        // every component of the normal is non-zero; grid -1: on z = x/2 + 3 with the first
        // vertex's y = 2^-70, so that the y coordinates spread over 80 bits (the rationals' case).
        RawMesh m;
        m.name = m.source = "ngon";
        const int g = grid < 0 ? 20 : grid;
        for (int k = 0; k < n; ++k) {
          const double t = 2 * M_PI * k / n;
          const double x = std::ldexp(std::nearbyint(std::ldexp(offset + 1000 * std::cos(t), g)), -g);
          double y = std::ldexp(std::nearbyint(std::ldexp(1000 * std::sin(t), g)), -g);
          if (grid < 0 && k == 0) y = std::ldexp(1.0, -70);
          m.vertices.push_back({x, y, grid < 0 ? x / 2 + 3 : x / 2 + y / 4 + 3});
        }
        m.faces.emplace_back();
        for (int k = 0; k < n; ++k) m.faces.back().push_back(k);
        Scene s;
        add_mesh(s, m);
        BOOST_REQUIRE_EQUAL(s.faces.size(), 1u);
        mpq_class nx, ny, nz;
        for (int k = 0; k < n; ++k) {
          const Vec3d& a = m.vertices[static_cast<std::size_t>(k)];
          const Vec3d& b = m.vertices[static_cast<std::size_t>((k + 1) % n)];
          nx += (mpq_class(a[1]) - mpq_class(b[1])) * (mpq_class(a[2]) + mpq_class(b[2]));
          ny += (mpq_class(a[2]) - mpq_class(b[2])) * (mpq_class(a[0]) + mpq_class(b[0]));
          nz += (mpq_class(a[0]) - mpq_class(b[0])) * (mpq_class(a[1]) + mpq_class(b[1]));
        }
        const Vector3& got = s.faces[0].normal;
        BOOST_CHECK(CGAL::exact(got.x()) == nx && CGAL::exact(got.y()) == ny && CGAL::exact(got.z()) == nz);
        BOOST_CHECK(nx != 0 && (ny != 0) == (grid >= 0) && nz != 0);
        ++faces;
      }
  BOOST_CHECK_EQUAL(faces, 72);
}

// split_regions(cells, by, in, out), checked cell by cell against the whole-region Booleans:
// in = cell ∩ by and out = cell − by (symmetric differences of area 0), in + out = cell.
void split_like_booleans(const std::vector<Region>& cells, const Region& by, std::vector<Region>& in,
                         std::vector<Region>& out) {
  split_regions(cells, by, in, out);
  BOOST_REQUIRE_EQUAL(in.size(), cells.size());
  BOOST_REQUIRE_EQUAL(out.size(), cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    BOOST_CHECK(symmetric_difference_area(in[k], intersection(cells[k], by)) == 0);
    BOOST_CHECK(symmetric_difference_area(out[k], difference(cells[k], by)) == 0);
    BOOST_CHECK(area(in[k]) + area(out[k]) == area(cells[k]));
  }
}

// split_regions splits each piece of each cell by the pieces and holes of `by` near it (by
// boxes). Against intersection() and difference() of the whole regions: cells of many small
// pieces and one large holed piece; `by` a large piece with a hole per grid square, islands in
// some holes, and a piece outside everything; coordinates in thirds, so that no box is exact.
BOOST_AUTO_TEST_CASE(split_regions_equals_whole_region_booleans) {
  auto square = [](FT x, FT y, FT s) {
    Point2 p[] = {{x, y}, {x + s, y}, {x + s, y + s}, {x, y + s}};
    return Polygon2(p, p + 4);
  };
  auto hole = [&](FT x, FT y, FT s) {
    Polygon2 q = square(x, y, s);
    q.reverse_orientation();
    return q;
  };
  const FT third = FT(1) / 3;
  Region by;
  PolygonWithHoles2 big(square(0, 0, 30));
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j) big.add_hole(hole(FT(3 * i + 1) + third, FT(3 * j + 1), FT(1) + third));
  by.push_back(big);
  for (int i = 0; i < 9; i += 2) by.push_back(PolygonWithHoles2(square(FT(3 * i + 1) + 2 * third, FT(3 * 4 + 1) + third, third)));  // islands
  by.push_back(PolygonWithHoles2(square(40, 40, 2)));  // outside every cell
  std::vector<Region> cells(3);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j)
      cells[(i + j) % 2].push_back(PolygonWithHoles2(square(FT(5 * i) / 2 - 1, FT(5 * j) / 2 - 1, FT(2) - third)));
  cells[2].push_back(PolygonWithHoles2(square(50, 50, 1)));  // meets nothing of `by`
  PolygonWithHoles2 frame(square(-2, 28, 45));  // over the top of `by`'s large piece and the far piece
  frame.add_hole(hole(0, 35, 10));
  cells[2].push_back(frame);
  std::vector<Region> in, out;
  split_like_booleans(cells, by, in, out);
  BOOST_CHECK(area(in[0]) > 0 && area(out[0]) > 0 && area(in[1]) > 0 && area(out[1]) > 0);
  BOOST_CHECK(area(in[2]) > 0);
}

// The same on shared boundaries, where the overlay's faces meet along edges of both regions:
// a holed cell and its hole's island both cut by a piece along their common edges; a cell of two
// squares meeting at a corner, each sharing an edge with a piece of `by`; a cell inside `by`'s
// hole, its boundary on the hole's. Every piece keeps the polygon set's orientation (outer ring
// counter-clockwise, holes clockwise).
BOOST_AUTO_TEST_CASE(split_regions_on_shared_edges_and_corners) {
  auto rect = [](FT x0, FT y0, FT x1, FT y1) {
    Point2 p[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return Polygon2(p, p + 4);
  };
  auto hole = [&](FT x0, FT y0, FT x1, FT y1) {
    Polygon2 q = rect(x0, y0, x1, y1);
    q.reverse_orientation();
    return q;
  };
  std::vector<Region> cells(4);
  PolygonWithHoles2 ring(rect(0, 0, 4, 4));
  ring.add_hole(hole(1, 1, 3, 3));
  cells[0].push_back(ring);
  cells[1].push_back(PolygonWithHoles2(rect(1, 1, 3, 3)));  // the island in cells[0]'s hole
  cells[2].push_back(PolygonWithHoles2(rect(5, 5, 6, 6)));  // two squares meeting at (6, 6)
  cells[2].push_back(PolygonWithHoles2(rect(6, 6, 7, 7)));
  cells[3].push_back(PolygonWithHoles2(rect(11, 1, 12, 2)));  // inside by's hole, on its boundary
  Region by;
  by.push_back(PolygonWithHoles2(rect(0, 0, 2, 4)));   // along cells[0]'s left edge and through the island
  by.push_back(PolygonWithHoles2(rect(6, 5, 8, 6)));   // sharing an edge with each square of cells[2]
  PolygonWithHoles2 framed(rect(10, 0, 14, 4));
  framed.add_hole(hole(11, 1, 13, 3));
  by.push_back(framed);
  std::vector<Region> in, out;
  split_like_booleans(cells, by, in, out);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    for (const Region* r : {&in[k], &out[k]})
      for (const auto& p : *r) {
        BOOST_CHECK(p.outer_boundary().orientation() == CGAL::COUNTERCLOCKWISE);
        for (auto h = p.holes_begin(); h != p.holes_end(); ++h) BOOST_CHECK(h->orientation() == CGAL::CLOCKWISE);
      }
  }
  BOOST_CHECK(area(in[0]) == 6 && area(out[0]) == 6);  // the ring's left strip [0,2]x[0,4] minus the hole's half
  BOOST_CHECK(area(in[1]) == 2 && area(out[1]) == 2);
  BOOST_CHECK(area(in[2]) == 0 && area(out[2]) == 2);  // edges shared, no area in common
  BOOST_CHECK(in[3].empty() && area(out[3]) == 1);
}

// LightCells on a face under three lights, each cell checked against the whole-region Booleans
// of the lights' lit and shadow regions (cell (a, b, c) = L0|S0 ∩ L1|S1 ∩ L2|S2, symmetric
// difference of area 0); the cells partition the face (areas sum to it, exactly), come in
// lit-first order, and add() returns the cells the new light reaches. Light 1 shares edges and
// a corner with light 0's pieces; light 2 reaches all of the face (no overlay), then a fourth
// light none of it, then a fifth splits the cells again.
BOOST_AUTO_TEST_CASE(light_cells_equal_the_booleans_of_every_lights_regions) {
  auto rect = [](FT x0, FT y0, FT x1, FT y1) {
    Point2 p[] = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return PolygonWithHoles2(Polygon2(p, p + 4));
  };
  const FT third = FT(1) / 3;
  const Region face{rect(0, 0, 12, 12)};
  auto complement = [&](const Region& lit) { return difference(face, lit); };
  // light 0: lit everywhere but two shadows, one with a lit island (a holed shadow piece)
  Region s0 = union_region({rect(1, 1, 5, 5), rect(7, 2, 10, 4)});
  s0 = difference(s0, {rect(2, 2, 3, 3)});
  const Region l0 = complement(s0);
  // light 1: shadows along light 0's edges (x = 5, y = 1) and through the island, in thirds
  const Region s1 = union_region({rect(5, 1, 8 + third, 6), rect(2 + third, 0, 4, 2 + 2 * third)});
  const Region l1 = complement(s1);
  const Region s5 = {rect(0, 6, 12, 12)};  // the fifth light: the upper half shadowed
  const Region l5 = complement(s5);
  LightCells cells(l0, s0);
  BOOST_CHECK_EQUAL(cells.cells().size(), 2u);
  std::vector<LightCells::Cell> reached = cells.add(l1, s1);
  BOOST_CHECK_EQUAL(cells.cells().size(), 4u);
  BOOST_CHECK_EQUAL(reached.size(), 2u);
  cells.add(face, {});  // light 2 reaches everything
  cells.add({}, face);  // light 3 nothing
  reached = cells.add(l5, s5);
  const std::vector<const Region*> lit{&l0, &l1, &face, nullptr, &l5}, shadow{&s0, &s1, nullptr, &face, &s5};
  const std::vector<LightCells::Cell> all = cells.cells();
  BOOST_CHECK_EQUAL(all.size(), 5u);  // light 5 splits only the cell of lights 0 and 1 (the others lie below y = 6)
  FT sum = 0;
  std::size_t painted = 0;
  for (std::size_t k = 0; k < all.size(); ++k) {
    const LightCells::Cell& c = all[k];
    BOOST_REQUIRE_EQUAL(c.lit.size(), 5u);
    if (k > 0) BOOST_CHECK(std::lexicographical_compare(all[k - 1].lit.begin(), all[k - 1].lit.end(), c.lit.begin(), c.lit.end(), [](char x, char y) { return x > y; }));
    Region want = face;
    for (std::size_t l = 0; l < 5; ++l) {
      const Region* r = c.lit[l] ? lit[l] : shadow[l];
      BOOST_REQUIRE(r != nullptr);
      want = intersection(want, *r);
    }
    BOOST_CHECK(area(c.region) > 0);
    BOOST_CHECK(symmetric_difference_area(c.region, want) == 0);
    for (const auto& p : c.region) {
      BOOST_CHECK(p.outer_boundary().orientation() == CGAL::COUNTERCLOCKWISE);
      for (auto h = p.holes_begin(); h != p.holes_end(); ++h) BOOST_CHECK(h->orientation() == CGAL::CLOCKWISE);
    }
    sum += area(c.region);
    if (c.lit[4]) {
      BOOST_REQUIRE(painted < reached.size());
      BOOST_CHECK(reached[painted].lit == c.lit);
      BOOST_CHECK(symmetric_difference_area(reached[painted].region, c.region) == 0);
      ++painted;
    }
  }
  BOOST_CHECK(sum == 144);
  BOOST_CHECK_EQUAL(painted, reached.size());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(scene)

BOOST_AUTO_TEST_CASE(a_lenient_mesh_takes_a_self_intersecting_face_as_its_even_odd_region) {
  // Real city data (RawMesh::lenient): a ring whose edges cross is taken as its even-odd region
  // (exact crossing point) and reported, the rest kept; without it the same face is an
  // InputError naming it. Ring (0,0) (4,0) (0,4) (1,4): edges 2 and 4 cross at (4/5, 16/5); the
  // region is the triangles (0,0) (4,0) X, area 32/5, and X (0,4) (1,4), area 2/5.
  RawMesh m = polygons({{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}, {1, 4, 0}},
                        {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}}, "city");
  Scene strict;
  BOOST_CHECK_THROW(add_mesh(strict, m), InputError);
  m.lenient = true;
  Scene s;
  add_mesh(s, m);
  FT a = 0;
  int parts = 0;
  for (const auto& f : s.faces)
    if (f.face_id == 0) {
      a += f.area().planar;
      ++parts;
      BOOST_CHECK(f.polygon.is_simple());
    }
  BOOST_CHECK(parts >= 2);
  BOOST_CHECK(a == FT(34) / FT(5));
  BOOST_CHECK_EQUAL(s.faces.back().face_id, 1);
  BOOST_CHECK_EQUAL(s.dropped_faces, 0);
  BOOST_REQUIRE_EQUAL(s.diagnostics.size(), 1u);
  BOOST_CHECK(s.diagnostics[0].what.find("self-intersecting face: taken as its even-odd region") == 0);
}

BOOST_AUTO_TEST_CASE(charts_are_counter_clockwise_and_lift_exactly) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 2, 3));
  add_mesh(s, polygons({{{0, 0, 0}, {3, 0, 1}, {3, 2, 2}, {0, 2, 1}}}));  // tilted plane
  for (const Face& f : s.faces) {
    BOOST_CHECK(f.polygon.orientation() == CGAL::COUNTERCLOCKWISE);
    for (std::size_t k = 0; k < f.vertices.size(); ++k) {
      BOOST_CHECK(f.lift(f.polygon[k]) == f.vertices[k]);
      BOOST_CHECK(f.chart(f.vertices[k]) == f.polygon[k]);
    }
  }
  // Bottom face: normal -z, chart drops z with swapped axes.
  BOOST_CHECK_EQUAL(s.faces[0].axis, 2);
  BOOST_CHECK(s.faces[0].normal.z() < 0);
  BOOST_CHECK(s.faces[0].area().planar == 2);
  // Tilted: normal ∝ (-1/3·..): area = |n| / 2 exactly as planar·sqrt(scale).
  const Face& t = s.faces.back();
  BOOST_CHECK_EQUAL(t.axis, 2);
  const FT a3_sq = t.normal.squared_length() / 4;
  BOOST_CHECK(t.area().planar * t.area().planar * t.area().scale_sq == a3_sq);
}

BOOST_AUTO_TEST_CASE(topology_closed_capped_convex) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1, true));
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1, false));
  add_mesh(s, make_quad(0, 0, 1, 1));
  BOOST_CHECK(s.meshes[0].closed && !s.meshes[0].capped && s.meshes[0].convex);
  BOOST_CHECK(!s.meshes[1].closed && s.meshes[1].capped && s.meshes[1].convex);
  BOOST_REQUIRE_EQUAL(s.meshes[1].solid_count, 1);
  const Solid& capped = s.solids[s.meshes[1].first_solid];
  BOOST_CHECK(!capped.closed && capped.capped && capped.convex);
  BOOST_REQUIRE_EQUAL(capped.caps.size(), 1u);
  BOOST_CHECK(capped.caps[0].z() < 0 && capped.caps[0].x() == 0 && capped.caps[0].y() == 0);
  BOOST_CHECK_EQUAL(s.meshes[1].face_count, 5);
  // A quad is "capped" by its own back side: closed as a zero-volume solid.
  BOOST_CHECK(s.meshes[2].capped);
  // Inward-facing box: closed, not convex.
  RawMesh in = make_box(0, 0, 0, 1, 1, 1, true);
  for (auto& f : in.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, in);
  BOOST_CHECK(s.meshes[3].closed && !s.meshes[3].convex);
}

// One mesh, several solids (scene.h, Solid): connected components through manifold edges, the
// vertices welded by exact coordinates, closed / capped / convex decided per solid.
BOOST_AUTO_TEST_CASE(solids_are_the_connected_components_of_a_mesh) {
  // Interleaved faces of two bottomless boxes, one far below the other: each is capped by its own
  // footprint (the cap test sees only its own vertices: the lower box lies on the positive side of
  // the upper box's cap plane), then a cube written with its own vertices per face, then an L prism.
  RawMesh a = make_box(0, 0, 0, 1, 1, 1, false), b = make_box(3, 0, -5, 4, 1, -4, false);
  RawMesh m;
  m.name = m.source = "mixed";
  auto append = [&m](const RawMesh& r, std::size_t f) {
    std::vector<int> idx;
    for (int v : r.faces[f]) {
      idx.push_back(static_cast<int>(m.vertices.size()));
      m.vertices.push_back(r.vertices[v]);
    }
    m.faces.push_back(idx);
  };
  for (std::size_t f = 0; f < 5; ++f) {
    append(a, f);
    append(b, f);
  }
  const RawMesh cube = make_box(10, 10, 10, 11, 12, 13, true);
  for (std::size_t f = 0; f < cube.faces.size(); ++f) append(cube, f);
  // Closed, not convex: an L outline extruded.
  const std::vector<std::array<double, 2>> outline{{20, 0}, {26, 0}, {26, 2}, {22, 2}, {22, 5}, {20, 5}};
  const int n = static_cast<int>(outline.size()), base = static_cast<int>(m.vertices.size());
  for (const auto& p : outline) m.vertices.push_back({p[0], p[1], 0});
  for (const auto& p : outline) m.vertices.push_back({p[0], p[1], 4});
  std::vector<int> bottom, top;
  for (int i = n - 1; i >= 0; --i) bottom.push_back(base + i);
  for (int i = 0; i < n; ++i) top.push_back(base + n + i);
  m.faces.push_back(bottom);
  m.faces.push_back(top);
  for (int i = 0; i < n; ++i) m.faces.push_back({base + i, base + (i + 1) % n, base + n + (i + 1) % n, base + n + i});

  Scene s;
  add_mesh(s, make_quad(-5, -5, 5, 5));  // a mesh of its own first: solid ids are scene-wide
  add_mesh(s, m);
  const Mesh& M = s.meshes[1];
  BOOST_REQUIRE_EQUAL(M.solid_count, 4);
  BOOST_CHECK_EQUAL(M.first_solid, 1);
  BOOST_CHECK(!M.closed && !M.capped && !M.convex);  // summaries: not one solid, not all closed
  const Solid &A = s.solids[1], &B = s.solids[2], &C = s.solids[3], &D = s.solids[4];
  BOOST_CHECK(A.faces == (std::vector<int>{1, 3, 5, 7, 9}));  // not contiguous
  BOOST_CHECK(B.faces == (std::vector<int>{2, 4, 6, 8, 10}));
  for (const Solid* c : {&A, &B}) {
    BOOST_CHECK(!c->closed && c->capped && c->convex);
    BOOST_CHECK_EQUAL(c->vertices.size(), 8u);  // welded: 20 indices, 8 points
    BOOST_REQUIRE_EQUAL(c->caps.size(), 1u);
    BOOST_CHECK(c->caps[0].z() < 0 && c->caps[0].x() == 0 && c->caps[0].y() == 0);
  }
  BOOST_CHECK(C.closed && !C.capped && C.convex && C.vertices.size() == 8u && C.faces.size() == 6u);
  BOOST_CHECK(D.closed && !D.convex && D.faces.size() == 8u);
  // Every face in exactly one solid, and Face::solid names it; loops follow the faces' vertices.
  std::vector<int> seen(s.faces.size(), 0);
  for (std::size_t k = 0; k < s.solids.size(); ++k) {
    const Solid& c = s.solids[k];
    BOOST_REQUIRE_EQUAL(c.loops.size(), c.faces.size());
    for (std::size_t i = 0; i < c.faces.size(); ++i) {
      const Face& f = s.faces[c.faces[i]];
      ++seen[c.faces[i]];
      BOOST_CHECK_EQUAL(f.solid, static_cast<int>(k));
      BOOST_REQUIRE_EQUAL(c.loops[i].size(), f.vertices.size());
      for (std::size_t v = 0; v < f.vertices.size(); ++v) BOOST_CHECK(c.vertices[c.loops[i][v]] == f.vertices[v]);
    }
  }
  BOOST_CHECK(std::all_of(seen.begin(), seen.end(), [](int x) { return x == 1; }));
}

BOOST_AUTO_TEST_CASE(edges_of_more_than_two_faces_do_not_join_solids) {
  // All with shared indices. Mesh 0: two cubes sharing the edge x = 1, y = 1: four faces use it,
  // so the cubes stay apart, each closed and convex. Mesh 1: two cubes sharing a whole face
  // (coincident, opposite faces): every edge of the shared square has four uses, so each of the
  // two coincident faces is a solid of its own and each cube's other five faces are a box capped
  // where that face is (a known limit: pairing the faces around such an edge by angle would keep
  // both cubes closed). Mesh 2: a cube with one face flipped is not closed: that face's edges run
  // the same way as their neighbours', so it is a solid of its own, the rest a capped box.
  auto one_mesh = [](const std::vector<RawMesh>& parts) {
    RawMesh m;
    m.name = m.source = "parts";
    std::map<Vec3d, int> index;
    for (const RawMesh& r : parts)
      for (const auto& f : r.faces) {
        std::vector<int> idx;
        for (int v : f) idx.push_back(index.emplace(r.vertices[v], static_cast<int>(index.size())).first->second);
        m.faces.push_back(idx);
      }
    m.vertices.resize(index.size());
    for (const auto& [p, v] : index) m.vertices[v] = p;
    return m;
  };
  Scene s;
  add_mesh(s, one_mesh({make_box(0, 0, 0, 1, 1, 1), make_box(1, 1, 0, 2, 2, 1)}));
  add_mesh(s, one_mesh({make_box(0, 0, 0, 1, 1, 1), make_box(1, 0, 0, 2, 1, 1)}));
  RawMesh flipped = make_box(0, 0, 0, 1, 1, 1);
  std::reverse(flipped.faces[2].begin(), flipped.faces[2].end());
  add_mesh(s, flipped);
  BOOST_REQUIRE_EQUAL(s.meshes[0].solid_count, 2);
  BOOST_REQUIRE_EQUAL(s.meshes[1].solid_count, 4);
  BOOST_REQUIRE_EQUAL(s.meshes[2].solid_count, 2);
  for (int k = 0; k < 2; ++k) BOOST_CHECK(s.solids[k].closed && s.solids[k].convex && s.solids[k].faces.size() == 6u);
  BOOST_CHECK(s.meshes[0].closed && !s.meshes[1].closed && !s.meshes[2].closed);
  // Mesh 1: cube 0's +x face (face 3 of its box) and cube 1's -x face (face 5) stand alone.
  const int f1 = s.meshes[1].first_face;
  int alone = 0, boxes = 0;
  for (int k = 2; k < 6; ++k) {
    const Solid& c = s.solids[k];
    if (c.faces.size() == 1u) {
      ++alone;
      BOOST_CHECK(c.faces[0] == f1 + 3 || c.faces[0] == f1 + 6 + 5);
    } else {
      boxes += c.faces.size() == 5u && c.capped && c.convex;
    }
  }
  BOOST_CHECK_EQUAL(alone, 2);
  BOOST_CHECK_EQUAL(boxes, 2);
  // Mesh 2: the flipped face alone; the cap of the rest faces where the face should have.
  const int f2 = s.meshes[2].first_face + 2;
  const Solid& rest = s.solids[s.meshes[2].first_solid];
  BOOST_CHECK(s.solids[s.meshes[2].first_solid + 1].faces == std::vector<int>{f2});
  BOOST_CHECK(rest.faces.size() == 5u && rest.capped && rest.convex);
  BOOST_REQUIRE_EQUAL(rest.caps.size(), 1u);
  BOOST_CHECK(rest.caps[0] * s.faces[f2].normal < 0);
}

// core/shells.h: first_crossing against CGAL's intersection construction. Triangles on a small
// integer grid share corners by index (as a welded solid's do), so that shared edges, shared
// vertices, coplanar overlaps and touching contacts are frequent. Two triangles meet improperly
// iff their intersection (a point, segment, triangle or polygon, constructed exactly) has a point
// outside the feature they share (a vertex or an edge; nothing when they share none).
BOOST_AUTO_TEST_CASE(shell_crossings_are_contacts_outside_the_shared_feature) {
  using detail::ShellTriangle;
  std::vector<Point3> pts;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 2; ++z) pts.emplace_back(x, y, z);
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(0, static_cast<int>(pts.size()) - 1);
  auto random_triangle = [&](int owner) {
    for (;;) {
      ShellTriangle t{{pick(rng), pick(rng), pick(rng)}, owner};
      if (!CGAL::collinear(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]])) return t;
    }
  };
  // Independent verdict: every point of the constructed intersection lies in the shared feature.
  auto expected = [&](const ShellTriangle& s, const ShellTriangle& t) {
    std::vector<int> shared;
    for (int a : s.v)
      if (std::find(t.v.begin(), t.v.end(), a) != t.v.end()) shared.push_back(a);
    const Kernel::Triangle_3 ts(pts[s.v[0]], pts[s.v[1]], pts[s.v[2]]), tt(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]);
    const auto x = CGAL::intersection(ts, tt);
    if (!x) return false;
    auto in_shared = [&](const Point3& q) {
      if (shared.size() == 1) return q == pts[shared[0]];
      if (shared.size() == 2) return Segment3(pts[shared[0]], pts[shared[1]]).has_on(q);
      return false;  // none shared: any contact; all three: the same triangle twice
    };
    std::vector<Point3> corners;
    if (const Point3* q = boost::get<Point3>(&*x)) corners = {*q};
    else if (const Segment3* e = boost::get<Segment3>(&*x)) corners = {e->source(), e->target()};
    else if (const auto* tr = boost::get<Kernel::Triangle_3>(&*x)) corners = {tr->vertex(0), tr->vertex(1), tr->vertex(2)};
    else corners = boost::get<std::vector<Point3>>(*x);
    return !std::all_of(corners.begin(), corners.end(), in_shared);
  };
  int crossing = 0, tested = 0;
  int by_shared[4][2] = {};
  for (int trial = 0; trial < 3000; ++trial) {
    ShellTriangle s = random_triangle(0), t = random_triangle(1);
    // Make shared corners frequent: copy 0-2 of s's corners into t.
    const int copy = trial % 3;
    for (int k = 0; k < copy; ++k) t.v[k] = s.v[(k + trial / 3) % 3];
    if (CGAL::collinear(pts[t.v[0]], pts[t.v[1]], pts[t.v[2]]) ||
        (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[0] == t.v[2]))
      continue;
    int shared = 0;
    for (int a : s.v) shared += std::find(t.v.begin(), t.v.end(), a) != t.v.end();
    const bool want = expected(s, t);
    const bool got = detail::first_crossing(pts, {s, t}).has_value();
    BOOST_CHECK_MESSAGE(got == want, "trial " << trial << ": shared " << shared << ", first_crossing " << got
                                             << ", intersection " << want);
    crossing += got;
    ++tested;
    ++by_shared[shared][want];
  }
  // Every case occurs both ways (else the comparison proves little).
  for (int k = 0; k < 3; ++k)
    BOOST_CHECK_MESSAGE(by_shared[k][0] > 20 && by_shared[k][1] > 20,
                        k << " shared: " << by_shared[k][0] << " proper, " << by_shared[k][1] << " crossing");
  BOOST_TEST_MESSAGE("shell pairs: " << tested << " tested, " << crossing << " crossing");
  // Triangles of one owner are never compared; the smallest crossing pair is reported.
  const ShellTriangle a{{0, 2, 12}, 0}, b{{0, 2, 12}, 0};
  BOOST_CHECK(!detail::first_crossing(pts, {a, b}));
  const ShellTriangle c{{0, 2, 12}, 5}, d{{0, 2, 12}, 3}, e{{0, 2, 12}, 4};
  BOOST_CHECK(detail::first_crossing(pts, {c, d, e}) == std::make_pair(3, 4));
}

// Solid::encloses: closed or capped solids that intersect themselves or point inward are taken as
// open, and reported; valid ones (convex or not, closed or capped) and flat sheets are not reported.
BOOST_AUTO_TEST_CASE(closed_solids_that_bound_no_volume_are_open) {
  // A cube of 12 triangles, one top corner pushed down through the bottom face: still closed and
  // consistently oriented, but its faces at that corner pierce the bottom.
  // An L outline extruded: closed, not convex, valid; without its bottom: capped, valid.
  auto l_prism = [](bool bottom) {
    RawMesh m;
    m.name = "L";
    m.source = "test";
    const std::vector<std::array<double, 2>> outline{{0, 0}, {6, 0}, {6, 2}, {2, 2}, {2, 5}, {0, 5}};
    const int n = static_cast<int>(outline.size());
    for (const auto& p : outline) m.vertices.push_back({p[0], p[1], 0});
    for (const auto& p : outline) m.vertices.push_back({p[0], p[1], 4});
    std::vector<int> low, top;
    for (int i = n - 1; i >= 0; --i) low.push_back(i);
    for (int i = 0; i < n; ++i) top.push_back(n + i);
    if (bottom) m.faces.push_back(low);
    m.faces.push_back(top);
    for (int i = 0; i < n; ++i) m.faces.push_back({i, (i + 1) % n, n + (i + 1) % n, n + i});
    return m;
  };
  Scene s;
  // A cube of 12 triangles (convex), and one whose top corner is pushed down through its bottom:
  // still closed and consistently oriented, but its faces at that corner pierce the bottom.
  add_mesh(s, triangulated_cube(0, 0, 0, 1, {1, 1, 1}, "test"));         // 0
  add_mesh(s, triangulated_cube(0, 0, 0, 1, {0.75, 0.75, -1}, "test"));  // 1: pierced
  RawMesh inward = make_box(0, 0, 0, 1, 1, 1, true);    // 2: inside out
  for (auto& f : inward.faces) std::reverse(f.begin(), f.end());
  add_mesh(s, inward);
  add_mesh(s, l_prism(true));                           // 3
  add_mesh(s, l_prism(false));                          // 4
  add_mesh(s, make_quad(0, 0, 1, 1));                   // 5: flat, capped by its back side
  std::vector<bool> closed, encloses;
  for (const Mesh& m : s.meshes) {
    BOOST_REQUIRE_EQUAL(m.solid_count, 1);
    closed.push_back(s.solids[m.first_solid].closed || s.solids[m.first_solid].capped);
    encloses.push_back(s.solids[m.first_solid].encloses);
  }
  BOOST_CHECK(closed == std::vector<bool>(6, true));
  BOOST_CHECK(encloses == (std::vector<bool>{true, false, false, true, true, false}));
  BOOST_CHECK(s.solids[0].convex && !s.solids[1].convex && s.solids[4].capped);
  std::vector<std::string> what;
  for (const auto& d : s.diagnostics) what.push_back(d.what);
  BOOST_REQUIRE_EQUAL(what.size(), 2u);
  BOOST_CHECK_MESSAGE(what[0].find("closed solid 1: face ") == 0 &&
                          what[0].find("meet other than along shared edges") != std::string::npos &&
                          what[0].find("taken as open") != std::string::npos, what[0]);
  BOOST_CHECK_MESSAGE(what[1].find("closed solid 2: encloses no positive volume") == 0, what[1]);
  BOOST_CHECK(s.diagnostics[0].where == "test: mesh 'test'");
}

BOOST_AUTO_TEST_CASE(transforms_are_exact) {
  Scene s;
  Transform rot;
  rot.A = {3, -4, 0, 4, 3, 0, 0, 0, 5};
  rot.t = {0.5, 0.25, 1e6};
  add_mesh(s, make_quad(0, 0, 1, 1), {}, rot);
  BOOST_CHECK(s.meshes[0].vertices[2] == Point3(FT(-1) / 2, FT(29) / 4, 1000000));
  BOOST_CHECK(s.faces[0].area().planar * s.faces[0].area().planar * s.faces[0].area().scale_sq == 625);
  BOOST_CHECK_EQUAL(s.faces[0].face_id, 0);
}

BOOST_AUTO_TEST_CASE(face_ids_count_across_meshes) {
  Scene s;
  add_mesh(s, make_box(0, 0, 0, 1, 1, 1));
  add_mesh(s, polygons({{{0, 0, 5}, {1, 0, 5}, {2, 0, 5}}, {{0, 0, 6}, {1, 0, 6}, {1, 1, 6}}}));
  BOOST_CHECK_EQUAL(s.input_faces, 8);
  BOOST_CHECK_EQUAL(s.dropped_faces, 1);
  BOOST_REQUIRE_EQUAL(s.faces.size(), 7u);
  BOOST_CHECK_EQUAL(s.faces[6].face_id, 7);
  BOOST_CHECK_EQUAL(s.faces[6].mesh_id, 1);
}

BOOST_AUTO_TEST_CASE(lights) {
  const Light east = sun_from_angles(90, 0);
  BOOST_CHECK(east.direction.x() == 1);
  BOOST_CHECK(CGAL::abs(east.direction.y()) < FT(1e-15));
  const Light north_high = sun_from_angles(0, 90);
  BOOST_CHECK(north_high.direction.z() == 1);
  BOOST_CHECK_THROW(sun_from_direction({0, 0, 0}), InputError);
  BOOST_CHECK_THROW(sun_from_direction({0, std::nan(""), 1}), InputError);
  BOOST_CHECK_THROW(point_light({0, 0, INFINITY}), InputError);
  BOOST_CHECK_THROW(point_light({0, 0, 1}, -1), InputError);
  BOOST_CHECK(point_light({0.5, 0, 1}).position == Point3(FT(1) / 2, 0, 1));
}

BOOST_AUTO_TEST_SUITE_END()
