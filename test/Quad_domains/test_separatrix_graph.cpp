// The separatrix graph: counts derived by hand on generated meshes, the shared meshes' table,
// the rotation system, the faces of the graph against the patches labelled on the mesh, and
// the tool's stats and graph commands.
#include "graph_checks.h"
#include "test_support.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/write_separatrices_OBJ.h>

#include <boost/graph/planar_face_traversal.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

namespace {

using namespace quad_domains_test;
namespace QD = CGAL::Quad_domains;
using QD::Node_kind;

// ---------------------------------------------------------------------------------------------
// Twisted cube, by hand. Belt positions t in [0, 4N) run counter-clockwise (seen from above)
// around the side faces; corners are at multiples of N. Crossing the seam going up adds the
// twist K; a line entering the top or bottom face at position t leaves it at 3N - t (from the
// sides y = 0, y = N) or 5N - t (from x = 0, x = N). Crossings: every time a line passes a
// non-corner position of the bottom or top boundary it crosses a cube-edge separatrix, and two
// lines crossing one face in perpendicular directions cross once inside it.
struct Cube_counts
{
  std::size_t crossings = 0;
  std::size_t vertical_separatrices = 0;
};

Cube_counts twisted_cube_by_hand(long n, long k)
{
  const long belt = 4 * n;
  auto mod = [belt](long t) { return ((t % belt) + belt) % belt; };
  auto across = [&](long t) { return (t / n) % 2 == 0 ? mod(3 * n - t) : mod(5 * n - t); };
  std::set<std::pair<long, long>> top_lines, bottom_lines; // (min, max) entry positions
  long ring_crossings = 0;
  std::size_t ends = 0;
  // Follow the vertical port of every corner: bottom corners go up, top corners go down.
  for(int start_top = 0; start_top < 2; ++start_top)
    for(long c = 0; c < 4; ++c) {
      long t = c * n; // position in the coordinates of the half we are in
      bool up = !start_top;
      for(;;) {
        if(up) {
          t = mod(t + k); // seam
          if(t % n == 0) break;
          const long q = across(t);
          top_lines.insert({std::min(t, q), std::max(t, q)});
          ring_crossings += 2;
          t = q;
          up = false;
        } else {
          t = mod(t - k);
          if(t % n == 0) break;
          const long q = across(t);
          bottom_lines.insert({std::min(t, q), std::max(t, q)});
          ring_crossings += 2;
          t = q;
          up = true;
        }
      }
      ++ends;
    }
  auto face_crossings = [n](const std::set<std::pair<long, long>>& lines) {
    long along_x = 0, along_y = 0; // lines entering from y = const sides vs x = const sides
    for(const auto& l : lines) ((l.first / n) % 2 == 0 ? along_x : along_y) += 1;
    return along_x * along_y;
  };
  Cube_counts c;
  c.crossings = std::size_t(ring_crossings / 2 + face_crossings(top_lines) + face_crossings(bottom_lines));
  c.vertical_separatrices = ends / 2;
  return c;
}

TEST(TwistedCube, UntwistedIsTheCube)
{
  for(std::size_t n : {2, 3, 8}) {
    Mesh m;
    QD::make_twisted_cube(n, 0, m);
    EXPECT_EQ(m.number_of_faces(), 6 * n * n);
    EXPECT_EQ(m.number_of_vertices(), 6 * n * n + 2);
    const Graph g = QD::extract_separatrix_graph(m);
    EXPECT_EQ(g.genus(), 0u);
    EXPECT_EQ(g.number_of_singular_nodes(), 8u);
    EXPECT_EQ(g.singular_valences(), (std::map<std::size_t, std::size_t>{{3, 8}}));
    EXPECT_EQ(g.number_of_separatrices(), 12u);
    EXPECT_EQ(g.total_separatrix_length(), 12 * n);
    EXPECT_EQ(g.number_of_crossings(), 0u);
    EXPECT_EQ(g.number_of_patches(), 6u);
    EXPECT_EQ(check_graph(m, g), 6u);
    check_face_traversal(m, g);
  }
}

TEST(TwistedCube, Figure4)
{
  // The paper's Fig. 4: 8 singularities, 12 separatrices crossing 10 times, 16 patches.
  Mesh m;
  QD::make_twisted_cube(2, 1, m);
  const Graph g = QD::extract_separatrix_graph(m);
  EXPECT_EQ(g.number_of_separatrices(), 12u);
  EXPECT_EQ(g.number_of_crossings(), 10u);
  EXPECT_EQ(g.number_of_patches(), 16u);
  EXPECT_EQ(check_graph(m, g), 16u);
}

TEST(TwistedCube, CountsByHand)
{
  for(auto nk : std::vector<std::pair<long, long>>{{2, 1}, {3, 1}, {5, 2}, {8, 1}, {8, 2}, {8, 3}, {8, 4}, {8, 9}, {16, 3}}) {
    Mesh m;
    QD::make_twisted_cube(std::size_t(nk.first), std::size_t(nk.second), m);
    const Graph g = QD::extract_separatrix_graph(m);
    const Cube_counts expected = twisted_cube_by_hand(nk.first, nk.second);
    SCOPED_TRACE("N = " + std::to_string(nk.first) + ", K = " + std::to_string(nk.second));
    EXPECT_EQ(expected.vertical_separatrices, 4u);
    EXPECT_EQ(g.number_of_singular_nodes(), 8u);
    EXPECT_EQ(g.number_of_separatrices(), 12u);
    EXPECT_EQ(g.number_of_crossings(), expected.crossings);
    EXPECT_GT(g.number_of_crossings(), 0u);
    EXPECT_EQ(long(g.number_of_patches()), long(expected.crossings) + 6); // P = X + S - 2
    EXPECT_EQ(check_graph(m, g), g.number_of_patches());
    check_face_traversal(m, g);
  }
}

TEST(TwistedCube, RotationIsCounterClockwiseAroundTheOutwardNormal)
{
  for(std::size_t k : {0, 1}) {
    Mesh m;
    QD::make_twisted_cube(8, k, m);
    const Graph g = QD::extract_separatrix_graph(m);
    const K::Point_3 center(4, 4, 4);
    std::size_t checked = 0;
    for(std::size_t n = 0; n < g.number_of_nodes(); ++n) {
      const auto v = g.node(n).vertex;
      const K::Point_3 p = m.point(v);
      const bool seam = std::abs(p.z() - 4.0) < 1.5; // sheared quads: skip
      if(seam) continue;
      const K::Vector_3 normal = CGAL::Polygon_mesh_processing::compute_vertex_normal(v, m);
      EXPECT_GT(normal * (p - center), 0.0);
      // Angles of the ports in the tangent plane must increase counter-clockwise.
      const auto& rot = g.rotation(n);
      K::Vector_3 e1 = m.point(m.target(g.dart_halfedge(rot[0]))) - p;
      e1 = e1 - (e1 * normal) * normal;
      const K::Vector_3 e2 = CGAL::cross_product(normal, e1);
      double last = -1;
      for(std::size_t d : rot) {
        const K::Vector_3 w = m.point(m.target(g.dart_halfedge(d))) - p;
        double a = std::atan2(w * e2, w * e1);
        if(a < -1e-9) a += 2 * M_PI;
        EXPECT_GT(a, last) << "node " << n;
        last = a;
      }
      ++checked;
    }
    EXPECT_GE(checked, 8u);
  }
}

// ---------------------------------------------------------------------------------------------
// Helical torus with one diagonal collapse at quad (i, j): singular vertices of valence 6 (the
// merged corners) and 3, 3. The two columns through the collapse close on themselves; the rows
// through it leave row r and come back on row r + shift, so they sweep every row congruent to
// j or j + 1 modulo gcd(shift, V). Each full row they sweep crosses the two columns once.

TEST(HelicalTorus, OneCollapseByHand)
{
  const std::size_t u = 10, v = 8;
  for(std::size_t shift : {0, 1, 2, 3, 4, 5}) {
    Mesh m;
    QD::make_helical_torus(u, v, shift, {{4, 3}}, m);
    const Graph g = QD::extract_separatrix_graph(m);
    SCOPED_TRACE("shift " + std::to_string(shift));
    const std::size_t gcd = std::gcd(shift, v);
    const std::size_t swept_rows = gcd == 1 ? v : 2 * v / gcd;
    EXPECT_EQ(m.number_of_faces(), u * v - 1);
    EXPECT_EQ(m.number_of_vertices(), u * v - 1);
    EXPECT_EQ(g.genus(), 1u);
    EXPECT_EQ(g.singular_valences(), (std::map<std::size_t, std::size_t>{{3, 2}, {6, 1}}));
    EXPECT_EQ(g.number_of_separatrices(), 6u);
    EXPECT_EQ(g.number_of_crossings(), 2 * (swept_rows - 2));
    EXPECT_EQ(g.number_of_patches(), g.number_of_crossings() + 3); // P = X + S - 2 + 2g
    EXPECT_EQ(check_graph(m, g), g.number_of_patches());
    check_face_traversal(m, g);
  }
}

TEST(HelicalTorus, SeveralCollapsesKeepEuler)
{
  Mesh m;
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}, {9, 0}}, m);
  const Graph g = QD::extract_separatrix_graph(m);
  EXPECT_EQ(g.number_of_singular_nodes(), 9u);
  EXPECT_EQ(long(g.number_of_patches()), long(g.number_of_crossings()) + g.patch_floor());
  EXPECT_GT(g.number_of_crossings(), 0u);
  EXPECT_EQ(check_graph(m, g), g.number_of_patches());
  EXPECT_THROW(QD::make_helical_torus(24, 16, 5, {{3, 3}, {4, 4}}, m), std::invalid_argument);
}

TEST(HelicalTorus, WithoutSingularitiesTheAnchorCutsItIntoRectangles)
{
  // No singular vertex: the first vertex is the anchor; its two grid loops (u and v, 4 ports)
  // wind round the helical torus, crossing each other at 7 more vertices, into 8 rectangles.
  Mesh m;
  QD::make_helical_torus(12, 8, 3, {}, m);
  const Graph g = QD::extract_separatrix_graph(m);
  EXPECT_EQ(g.number_of_singular_nodes(), 0u);
  ASSERT_EQ(g.number_of_anchors(), 1u);
  EXPECT_EQ(g.node_of_vertex(*m.vertices().begin()), 0u);
  EXPECT_EQ(g.node(0).valence, 4u);
  EXPECT_EQ(g.number_of_separatrices(), 2u);
  EXPECT_EQ(long(g.number_of_patches()), long(g.number_of_crossings()) + g.patch_floor());
  EXPECT_EQ(g.number_of_rectangular_patches(), g.number_of_patches());
  EXPECT_EQ(check_graph(m, g), g.number_of_patches());
}

// ---------------------------------------------------------------------------------------------
// Boundaries: a 5 x 5 grid with the middle quad removed. Outer corners (valence 2) and hole
// corners (valence 4 on the boundary) are singular; each hole corner sends two separatrices
// straight to the outer boundary, where they end at boundary nodes.

TEST(Boundary, GridWithHole)
{
  Mesh m;
  QD::make_quad_grid(5, 5, {{2, 2}}, m);
  const Graph g = QD::extract_separatrix_graph(m);
  EXPECT_EQ(g.number_of_boundary_loops(), 2u);
  EXPECT_EQ(g.singular_valences(), (std::map<std::size_t, std::size_t>{{2, 4}, {4, 4}}));
  std::size_t boundary_nodes = 0, on_boundary = 0;
  for(std::size_t n = 0; n < g.number_of_nodes(); ++n) boundary_nodes += g.node(n).kind == Node_kind::boundary;
  for(const auto& s : g.separatrices()) on_boundary += s.on_boundary;
  EXPECT_EQ(boundary_nodes, 8u);
  EXPECT_EQ(g.number_of_crossings(), 0u);
  EXPECT_EQ(g.number_of_separatrices(), 8u + 12u + 4u);
  EXPECT_EQ(on_boundary, 16u);
  EXPECT_EQ(g.number_of_patches(), 8u);
  EXPECT_EQ(check_graph(m, g), 8u);
  check_face_traversal(m, g);
}

// ---------------------------------------------------------------------------------------------
// Slanted crossings (R1'): on a 6 x 6 grid, a vertical separatrix A that drifts by one step
// where it meets a horizontal one B shares that step's edge with B: one crossing, four
// rectangles, as for the straight crossing. Both directions of each, drifting either way.

using Chain = std::vector<halfedge_descriptor>;

// The chain through the grid points `xy` (consecutive ones adjacent).
Chain grid_chain(const Mesh& m, const std::vector<std::array<int, 2>>& xy)
{
  std::map<std::array<int, 2>, vertex_descriptor> at;
  for(auto v : m.vertices()) at[{int(std::lround(m.point(v).x())), int(std::lround(m.point(v).y()))}] = v;
  Chain c;
  for(std::size_t i = 1; i < xy.size(); ++i) c.push_back(CGAL::halfedge(at.at(xy[i - 1]), at.at(xy[i]), m).first);
  return c;
}

Chain reversed(const Mesh& m, Chain c)
{
  std::reverse(c.begin(), c.end());
  for(auto& h : c) h = m.opposite(h);
  return c;
}

std::vector<std::array<int, 2>> column(int x, int y0, int y1)
{
  std::vector<std::array<int, 2>> p;
  for(int y = y0; y <= y1; ++y) p.push_back({x, y});
  return p;
}

TEST(SlantedCrossing, OneCrossingAndFourRectangles)
{
  Mesh m;
  QD::make_quad_grid(6, 6, {}, m);
  const std::vector<Chain> boundary = QD::extract_separatrix_graph(m).halfedge_chains();
  std::vector<std::array<int, 2>> row;
  for(int x = 0; x <= 6; ++x) row.push_back({x, 3});
  for(int drift : {+1, -1}) {
    // Up x = 2 to the row, one step along it, on up from x = 2 + drift.
    std::vector<std::array<int, 2>> a = column(2, 0, 3), up = column(2 + drift, 3, 6);
    a.insert(a.end(), up.begin(), up.end());
    for(bool a_down : {false, true})
      for(bool b_left : {false, true}) {
        SCOPED_TRACE("drift " + std::to_string(drift) + (a_down ? ", A down" : ", A up") + (b_left ? ", B left" : ", B right"));
        std::vector<Chain> chains = boundary;
        const Chain ca = grid_chain(m, a), cb = grid_chain(m, row);
        chains.push_back(a_down ? reversed(m, ca) : ca);
        chains.push_back(b_left ? reversed(m, cb) : cb);
        EXPECT_EQ(check_rules(m, chains), 0u);
        const Graph g(m, chains);
        EXPECT_EQ(g.number_of_slanted_crossings(), 1u);
        EXPECT_EQ(g.number_of_crossings(), 1u);
        EXPECT_EQ(g.number_of_patches(), 4u);
        EXPECT_EQ(check_graph(m, g, false), 4u);
        check_face_traversal(m, g);
        // The node is where A turns onto the shared edge; the edge's other end is no node.
        const halfedge_descriptor shared = grid_chain(m, {{2, 3}, {2 + drift, 3}}).front();
        const vertex_descriptor turn = a_down ? m.target(shared) : m.source(shared);
        ASSERT_NE(g.node_of_vertex(turn), Graph::none);
        EXPECT_EQ(g.node(g.node_of_vertex(turn)).kind, Node_kind::crossing);
        EXPECT_EQ(g.node_of_vertex(a_down ? m.source(shared) : m.target(shared)), Graph::none);
        EXPECT_EQ(g.slanted_separatrix_of_halfedge(shared), chains.size() - 2);
        EXPECT_EQ(g.separatrix_of_halfedge(shared), chains.size() - 1);
        EXPECT_THROW(QD::make_quad_domain(g), std::invalid_argument);
        // The OBJ output stays one 'l' line per separatrix; read back, the same graph.
        std::stringstream obj;
        ASSERT_TRUE(QD::write_separatrices_OBJ(obj, g));
        std::vector<Chain> lines;
        std::vector<vertex_descriptor> by_number(1);
        for(auto v : m.vertices()) by_number.push_back(v);
        for(std::string line; std::getline(obj, line);) {
          if(line.rfind("l ", 0) != 0) continue;
          std::istringstream in(line.substr(2));
          std::size_t u, v;
          in >> u;
          lines.emplace_back();
          while(in >> v) {
            lines.back().push_back(CGAL::halfedge(by_number[u], by_number[v], m).first);
            u = v;
          }
        }
        EXPECT_TRUE(lines == chains);
        EXPECT_EQ(Graph(m, lines).number_of_slanted_crossings(), 1u);
      }
  }
}

// The trap of pairing turns by their sides alone: in a staircase, the step between two turn
// pairs also has turns at both of its ends, yet a separatrix straight along it breaks patches.
TEST(SlantedCrossing, NotOnTheStepBetweenTwoTurnPairs)
{
  Mesh m;
  QD::make_quad_grid(6, 6, {}, m);
  std::vector<Chain> chains = QD::extract_separatrix_graph(m).halfedge_chains();
  chains.push_back(grid_chain(m, {{1, 0}, {1, 1}, {2, 1}, {2, 2}, {3, 2}, {3, 3}, {3, 4}, {3, 5}, {3, 6}}));
  chains.push_back(grid_chain(m, column(2, 0, 6)));
  EXPECT_GT(check_rules(m, chains, false), 0u);
  // The same staircase crossed at a transverse step is fine.
  chains.back() = grid_chain(m, {{0, 1}, {1, 1}, {2, 1}, {3, 1}, {4, 1}, {5, 1}, {6, 1}});
  EXPECT_EQ(check_rules(m, chains), 0u);
  const Graph g(m, chains);
  EXPECT_EQ(g.number_of_slanted_crossings(), 1u);
  EXPECT_EQ(check_graph(m, g, false), g.number_of_patches());
}

// ---------------------------------------------------------------------------------------------
// Creases (Sec. 3.7): separatrices lying on sharp edges are tagged.

TEST(Creases, CubeEdgesAreTagged)
{
  for(std::size_t k : {0, 1}) {
    Mesh m;
    QD::make_twisted_cube(8, k, m);
    auto sharp = m.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 60, sharp);
    const Graph g = QD::extract_separatrix_graph(m, CGAL::parameters::edge_is_constrained_map(sharp));
    std::size_t tagged = 0;
    for(const auto& s : g.separatrices()) tagged += s.on_crease;
    // Untwisted, all 12 cube edges are sharp; twisted, the 4 vertical separatrices leave them.
    EXPECT_EQ(tagged, k == 0 ? 12u : 8u);
  }
}

// ---------------------------------------------------------------------------------------------
// The shared meshes: S, X, P exactly as in ../shared/data/SOURCES.md.

struct Expected
{
  const char* file;
  std::size_t genus, singular, crossings, patches;
};

const Expected shared_table[] = {
    {"bolt_quad.obj", 0, 24, 30, 52},          {"bunny_quad.obj", 0, 50, 131, 179},
    {"drillhole_quad.off", 0, 26, 192, 216},   {"fandisk_quad.off", 0, 30, 380, 408},
    {"fertility_fine_quad.obj", 4, 38, 84, 128}, {"fertility_quad.off", 4, 48, 2217, 2271},
    {"holes3_quad.obj", 3, 32, 32, 68},        {"joint_quad.obj", 2, 44, 658, 704},
    {"rockerarm_quad.obj", 1, 30, 45, 75},     {"sculpt_quad.obj", 2, 16, 60, 78},
    {"torus_regular_quad.off", 1, 0, 0, 1},
};

TEST(SharedMeshes, TableOfSources)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const Expected& e : shared_table) {
    SCOPED_TRACE(e.file);
    Mesh m;
    const QD::Input_report report = QD::read_quad_mesh(dir + "/" + e.file, m);
    ASSERT_FALSE(report.has_errors());
    const Graph g = QD::extract_separatrix_graph(m);
    EXPECT_EQ(g.genus(), e.genus);
    EXPECT_EQ(g.number_of_singular_nodes(), e.singular);
    EXPECT_EQ(g.number_of_crossings(), e.crossings);
    EXPECT_EQ(g.number_of_patches(), e.patches);
    // The tool says the same.
    const auto r = quad_domains_test::run_tool("stats '" + dir + "/" + e.file + "' --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    for(const std::string& kv : {"\"genus\": " + std::to_string(e.genus), "\"singular_nodes\": " + std::to_string(e.singular),
                                "\"crossings\": " + std::to_string(e.crossings), "\"patches\": " + std::to_string(e.patches),
                                "\"rectangular_patches\": " + std::to_string(e.patches)})
      EXPECT_NE(r.out.find(kv + ",\n"), std::string::npos) << kv << " in " << r.out;
    const std::size_t rectangles = check_graph(m, g);
    // A mesh without singular vertices has its anchor, a node of valence 4 like a crossing.
    const std::size_t anchors = g.number_of_nodes() - e.singular - e.crossings;
    EXPECT_EQ(anchors, e.singular > 0 ? 0u : 1u);
    EXPECT_EQ(rectangles, e.patches);
    EXPECT_EQ(long(e.patches), long(e.crossings) + long(e.singular) + long(anchors) - 2 + 2 * long(e.genus));
    if(anchors == 0) check_face_traversal(m, g); // an anchor's loops are self-loops, which boost's traversal does not take
  }
}

// ---------------------------------------------------------------------------------------------
// The tool.

TEST(Tool, StatsJsonOnGeneratedCube)
{
  const auto dir = quad_domains_test::fresh_dir("stats");
  const std::string file = (dir / "cube.off").string();
  ASSERT_EQ(quad_domains_test::run_tool("generate twisted-cube --size 2 --twist 1 -o '" + file + "'").exit_code, 0);
  const auto r = quad_domains_test::run_tool("stats '" + file + "' --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for(const char* kv : {"\"vertices\": 26", "\"faces\": 24", "\"genus\": 0", "\"singular_nodes\": 8",
                        "\"separatrices\": 12", "\"crossings\": 10", "\"patches\": 16", "\"rectangular_patches\": 16"})
    EXPECT_NE(r.out.find(kv), std::string::npos) << kv << " in " << r.out;
}

TEST(Tool, GraphObjListsSeparatricesOverInputVertices)
{
  const auto dir = quad_domains_test::fresh_dir("graph");
  const std::string in = (dir / "torus.obj").string(), out = (dir / "seps.obj").string();
  ASSERT_EQ(quad_domains_test::run_tool("generate helical-torus --u 10 --v 8 --shift 3 --collapse 4,3 -o '" + in + "'").exit_code, 0);
  const auto r = quad_domains_test::run_tool("graph '" + in + "' -o '" + out + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;

  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(in, m).has_errors());
  std::ifstream is(out);
  std::string line;
  std::vector<std::array<double, 3>> v;
  std::vector<std::vector<std::size_t>> l;
  while(std::getline(is, line)) {
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if(tag == "v") {
      std::array<double, 3> p;
      ls >> p[0] >> p[1] >> p[2];
      v.push_back(p);
    } else if(tag == "l") {
      l.emplace_back();
      std::size_t i;
      while(ls >> i) l.back().push_back(i);
    }
  }
  ASSERT_EQ(v.size(), m.number_of_vertices());
  for(auto u : m.vertices()) {
    EXPECT_EQ(v[u][0], m.point(u).x());
    EXPECT_EQ(v[u][1], m.point(u).y());
    EXPECT_EQ(v[u][2], m.point(u).z());
  }
  ASSERT_EQ(l.size(), 6u);
  const Graph g = QD::extract_separatrix_graph(m);
  std::size_t edges = 0;
  for(const auto& poly : l) {
    ASSERT_GE(poly.size(), 2u);
    EXPECT_TRUE(g.is_singular(vertex_descriptor(poly.front() - 1)));
    EXPECT_TRUE(g.is_singular(vertex_descriptor(poly.back() - 1)));
    for(std::size_t i = 0; i + 1 < poly.size(); ++i) {
      EXPECT_TRUE(m.halfedge(vertex_descriptor(poly[i] - 1), vertex_descriptor(poly[i + 1] - 1)) != Mesh::null_halfedge());
      if(i > 0) {
        EXPECT_FALSE(g.is_singular(vertex_descriptor(poly[i] - 1)));
      }
    }
    edges += poly.size() - 1;
  }
  EXPECT_EQ(edges, g.total_separatrix_length());
}

TEST(Tool, UsageErrorsExitWithTwo)
{
  for(const char* args : {"", "frobnicate", "stats", "stats a.off b.off", "graph x.off", "generate sphere -o x.off",
                          "generate twisted-cube --size 1 -o x.off", "generate twisted-cube --size abc -o x.off",
                          "stats x.off --bogus"}) {
    const auto r = quad_domains_test::run_tool(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind("quad_domains: error: ", 0), 0u) << r.err;
  }
  EXPECT_EQ(quad_domains_test::run_tool("--help").exit_code, 0);
  EXPECT_EQ(quad_domains_test::run_tool("stats --help").exit_code, 0);
}

TEST(Tool, DemoWritesItsOutputs)
{
  const auto dir = quad_domains_test::fresh_dir("demo");
  const auto r = quad_domains_test::run_tool("demo -o '" + dir.string() + "'");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for(const char* f : {"twisted_cube.off", "summary.json", "separatrices_before.obj", "separatrices_after.obj", "patches.ply"})
    EXPECT_TRUE(std::filesystem::exists(dir / f)) << f;
  EXPECT_NE(r.out.find("crossings"), std::string::npos);
  // The demo's twisted cube reaches the floor of 6 patches (the paper's Fig. 4).
  EXPECT_NE(quad_domains_test::slurp(dir / "summary.json").find("\"after\": {\"separatrices\": 12, \"crossings\": 0, \"patches\": 6,"),
            std::string::npos);
  // Nothing temporary is left behind.
  for(const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_NE(e.path().filename().string()[0], '.');
}

} // namespace
