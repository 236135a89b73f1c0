// The abstract domain (Sec. 4.1) and its sizing (Sec. 4.6): the gluing of every rectangle side
// re-derived from the mesh faces on both sides of its arc; the maps across sides; sizes equal
// wherever sides must be equal.
#include "graph_checks.h"
#include "test_support.h"

#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/size_quad_domain.h>

#include <cmath>
#include <iostream>
#include <numeric>

namespace {

using namespace quad_domains_test;
namespace QD = CGAL::Quad_domains;
typedef std::vector<halfedge_descriptor> Chain;

// The halfedges along side `s`, oriented with its rectangle on their left.
Chain side_chain(const Graph& g, const QD::Quad_domain& d, QD::Domain_side s)
{
  const std::size_t dart = d.rectangle(s.rectangle).darts[s.side];
  Chain c = g.arc(dart / 2).halfedges;
  if(!Graph::is_forward_dart(dart)) {
    std::reverse(c.begin(), c.end());
    for(auto& h : c) h = g.mesh().opposite(h);
  }
  return c;
}

void expect_consistent_domain(const std::string& name, const Mesh& m, const Graph& g)
{
  SCOPED_TRACE(name);
  const QD::Quad_domain d = QD::make_quad_domain(g);
  ASSERT_EQ(d.number_of_rectangles(), g.number_of_patches());

  // Gluing from the mesh alone: the faces left of a side are its rectangle's patch, those on
  // the right all one other patch (no T-junction), whose rectangle has the same halfedges,
  // reversed, as the glued side.
  std::size_t sides = 0, wrong_left = 0, wrong_right = 0, wrong_chain = 0, wrong_map = 0;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      ++sides;
      const QD::Domain_side s{r, k}, t = d.glued(s);
      const Chain c = side_chain(g, d, s);
      ASSERT_FALSE(c.empty());
      const std::size_t right_patch = g.patch_of_face(m.face(m.opposite(c.front())));
      for(halfedge_descriptor h : c) {
        wrong_left += g.patch_of_face(m.face(h)) == d.rectangle(r).patch ? 0 : 1;
        wrong_right += g.patch_of_face(m.face(m.opposite(h))) == right_patch ? 0 : 1;
      }
      EXPECT_EQ(d.rectangle_of_patch(right_patch), t.rectangle);
      Chain back = side_chain(g, d, t);
      std::reverse(back.begin(), back.end());
      for(auto& h : back) h = m.opposite(h);
      wrong_chain += back == c ? 0 : 1;
      EXPECT_EQ(d.glued(t), s);
      // The corners of the side land on those of the glued side, in reverse order, and the
      // map back undoes the map across.
      auto near = [](std::array<double, 2> a, std::array<double, 2> b) {
        return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) < 1e-9;
      };
      if(d.rectangle(r).size[0] > 0) {
        const auto a = d.corner_point(r, k), b = d.corner_point(r, k + 1);
        if(!near(d.across(s, a[0], a[1]), d.corner_point(t.rectangle, t.side + 1)) ||
           !near(d.across(s, b[0], b[1]), d.corner_point(t.rectangle, t.side)))
          ++wrong_map;
        const std::array<double, 2> x{0.3 * a[0] + 0.2 * b[0] + 0.1, 0.4 * a[1] + 0.1 * b[1] + 0.2};
        const auto y = d.across(s, x[0], x[1]);
        if(!near(d.across(t, y[0], y[1]), x)) ++wrong_map;
        // The corners of both sides are the same graph nodes.
        EXPECT_EQ(d.rectangle(r).corners[k], d.rectangle(t.rectangle).corners[(t.side + 1) % 4]);
      }
    }
  EXPECT_EQ(sides, 2 * g.number_of_arcs()); // closed: every arc is two sides
  EXPECT_EQ(wrong_left, 0u);
  EXPECT_EQ(wrong_right, 0u);
  EXPECT_EQ(wrong_chain, 0u);
  EXPECT_EQ(wrong_map, 0u);

  // Corners meet at the nodes with their valence: as many rectangles as darts around the node.
  std::size_t valence_sum = 0;
  for(std::size_t n = 0; n < g.number_of_nodes(); ++n) {
    EXPECT_EQ(d.node_valence(n), g.rotation(n).size());
    valence_sum += d.node_valence(n);
  }
  EXPECT_EQ(valence_sum, 4 * d.number_of_rectangles());
}

void expect_consistent_sizes(const std::string& name, QD::Quad_domain& d, const Graph& g, double edge_length)
{
  SCOPED_TRACE(name);
  const std::vector<double> lengths = QD::surface_side_lengths(d, g);
  const auto [w_min, w_max] = QD::scale_interval_for_edge_length(edge_length);
  const QD::Domain_sizing s = QD::size_quad_domain(d, lengths, w_min, w_max);
  EXPECT_GE(s.scale, w_min);
  EXPECT_LE(s.scale, w_max);
  std::size_t unequal = 0;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r) {
    const auto& size = d.rectangle(r).size;
    EXPECT_GE(size[0], 1u);
    EXPECT_GE(size[1], 1u);
    for(unsigned k = 0; k < 4; ++k) {
      const QD::Domain_side t = d.glued({r, k});
      unequal += size[k % 2] == d.rectangle(t.rectangle).size[t.side % 2] ? 0 : 1;
    }
  }
  EXPECT_EQ(unequal, 0u);
  // The least-squares length of a class is the mean of its sides; no sampled w rounds better
  // than the chosen one at either end of the interval.
  std::vector<double> sum(d.number_of_side_classes(), 0), count(d.number_of_side_classes(), 0);
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      sum[d.side_class({r, k})] += lengths[4 * r + k];
      count[d.side_class({r, k})] += 1;
    }
  for(std::size_t c = 0; c < sum.size(); ++c) EXPECT_NEAR(s.class_lengths[c], sum[c] / count[c], 1e-9 * (1 + sum[c]));
  for(double w : {w_min, w_max}) {
    QD::Quad_domain copy = d;
    const QD::Domain_sizing at = QD::size_quad_domain(copy, lengths, w, w, 1);
    EXPECT_GE(at.rounding_error, s.rounding_error);
  }
  // Total size tracks the target: halving the edge length doubles each size, roughly.
  const double total = std::accumulate(lengths.begin(), lengths.end(), 0.0);
  double sized = 0;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) sized += double(d.rectangle(r).size[k % 2]);
  std::cout << name << ": " << d.number_of_rectangles() << " rectangles, " << d.number_of_side_classes()
            << " side classes, w = " << s.scale << ", rounding error " << s.rounding_error << "\n";
  EXPECT_GT(sized, 0.5 * total / edge_length);
  EXPECT_LT(sized, 2.0 * total / edge_length + 4.0 * double(d.number_of_rectangles()));
}

double mean_edge_length(const Mesh& m)
{
  double total = 0;
  for(auto e : m.edges()) total += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return total / double(m.number_of_edges());
}

void check_mesh(const std::string& name, const Mesh& m)
{
  auto r = CGAL::simplify_quad_domain(m);
  for(const Graph* g : {&r.initial_graph, &r.simplified_graph}) {
    if(g->number_of_rectangular_patches() != g->number_of_patches()) continue;
    expect_consistent_domain(name, m, *g);
    QD::Quad_domain d = QD::make_quad_domain(*g);
    expect_consistent_sizes(name, d, *g, mean_edge_length(m));
    expect_consistent_domain(name + " (sized)", m, *g);
  }
}

TEST(Quad_domain, GluingMatchesTheMeshOnGeneratedMeshes)
{
  Mesh m;
  QD::make_twisted_cube(8, 1, m);
  check_mesh("twisted cube 8/1", m);
  QD::make_twisted_cube(16, 3, m);
  check_mesh("twisted cube 16/3", m);
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m);
  check_mesh("helical torus", m);
}

TEST(Quad_domain, GluingMatchesTheMeshOnSharedMeshes)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* file : {"fandisk_quad.off", "fertility_quad.off", "drillhole_quad.off", "sculpt_quad.obj", "bolt_quad.obj"}) {
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(dir + "/" + file, m).has_errors());
    check_mesh(file, m);
  }
}

TEST(Quad_domain, ANonRectangularPatchIsReported)
{
  Mesh m;
  QD::make_helical_torus(12, 8, 0, {}, m); // no singularity: one patch, a torus
  const Graph g = QD::extract_separatrix_graph(m);
  ASSERT_EQ(g.number_of_patches(), 1u);
  try {
    QD::make_quad_domain(g);
    FAIL() << "no exception";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("patch 0"), std::string::npos) << e.what();
  }
}

TEST(Quad_domain, SizingRejectsABadInterval)
{
  Mesh m;
  QD::make_twisted_cube(8, 1, m);
  const Graph g = QD::extract_separatrix_graph(m);
  QD::Quad_domain d = QD::make_quad_domain(g);
  const std::vector<double> lengths = QD::surface_side_lengths(d, g);
  EXPECT_THROW(QD::size_quad_domain(d, lengths, 0.0, 1.0), std::invalid_argument);
  EXPECT_THROW(QD::size_quad_domain(d, lengths, 2.0, 1.0), std::invalid_argument);
  EXPECT_THROW(QD::scale_interval_for_edge_length(-1.0), std::invalid_argument);
}

} // namespace
