// The abstract domain (Sec. 4.1) and its sizing (Sec. 4.6): the gluing of every rectangle side
// re-derived from the mesh faces on both sides of its arc; the maps across sides; sizes equal
// wherever sides must be equal.
#include "graph_checks.h"
#include "remesh_checks.h"
#include "test_support.h"

#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/internal/Mesh_topology.h>
#include <CGAL/Quad_domains/internal/Parametrization_locator.h>
#include <CGAL/Quad_domains/size_quad_domain.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/helpers.h>

#include <cctype>
#include <fstream>
#include <map>
#include <set>
#include <tuple>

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

// Of the triangles of `p` laid in `domains`: how many are laid nowhere, folded, and flat
// (of zero area, as a triangle with three corners on one side of a rectangle is).
std::array<std::size_t, 3> laid_folded_and_flat(const QD::Interpolation_domains& domains, const QD::Quad_domain_parametrization& p)
{
  std::array<std::size_t, 3> n{{0, 0, 0}};
  for(const QD::Parametrized_triangle& t : p.triangles) {
    const auto& x = p.vertex_points;
    const QD::Laid_triangle l = domains.lay({{x[t.vertices[0]], x[t.vertices[1]], x[t.vertices[2]]}});
    if(l.domain == QD::Laid_triangle::none) ++n[0];
    else if(l.signed_area() < -1e-12) ++n[1];
    else if(!(l.signed_area() > 1e-12)) ++n[2];
  }
  return n;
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

// The objective of Sizing_fit::shapes for class lengths `l`, at its best common scale: per
// rectangle of width W and height H (means of opposite measured sides), weight W H / mean,
// (log l_u - log l_v - log(W / H))^2 + weight_of_size (log l_u + log l_v - log(W H) + 2 c)^2.
double shape_objective(const QD::Quad_domain& d, const std::vector<double>& lengths, const std::vector<double>& l)
{
  std::vector<double> weight, aspect, size;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r) {
    const double w = 0.5 * (lengths[4 * r] + lengths[4 * r + 2]), h = 0.5 * (lengths[4 * r + 1] + lengths[4 * r + 3]);
    if(!(w > 0 && h > 0)) continue;
    const double u = std::log(l[d.side_class({r, 0})]), v = std::log(l[d.side_class({r, 1})]);
    weight.push_back(w * h);
    aspect.push_back(u - v - std::log(w / h));
    size.push_back(u + v - std::log(w * h));
  }
  const double total = std::accumulate(weight.begin(), weight.end(), 0.0);
  double mean_size = 0;
  for(std::size_t i = 0; i < weight.size(); ++i) mean_size += weight[i] * size[i] / total;
  double j = 0;
  for(std::size_t i = 0; i < weight.size(); ++i)
    j += weight[i] / (total / double(weight.size())) *
         (aspect[i] * aspect[i] + QD::shape_fit_size_weight * (size[i] - mean_size) * (size[i] - mean_size));
  return j;
}

void expect_consistent_sizes(const std::string& name, QD::Quad_domain& d, const Graph& g, double edge_length)
{
  SCOPED_TRACE(name);
  const std::vector<double> lengths = QD::surface_side_lengths(d, g);
  const auto [w_min, w_max] = QD::scale_interval_for_edge_length(edge_length);
  const QD::Domain_sizing s = QD::size_quad_domain(d, lengths, w_min, w_max, 1001, QD::Sizing_fit::lengths);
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
  // The spread of a class bounds the ratio of any two of its sides, and one pair reaches it.
  ASSERT_EQ(s.class_spreads.size(), d.number_of_side_classes());
  std::vector<double> ratio(d.number_of_side_classes(), 1);
  for(std::size_t i = 0; i < lengths.size(); ++i)
    for(std::size_t j = 0; j < lengths.size(); ++j) {
      const std::size_t c = d.side_class({i / 4, unsigned(i % 4)});
      if(c == d.side_class({j / 4, unsigned(j % 4)}) && lengths[j] > 0 && lengths[i] > 0) ratio[c] = (std::max)(ratio[c], lengths[i] / lengths[j]);
    }
  for(std::size_t c = 0; c < ratio.size(); ++c) EXPECT_NEAR(s.class_spreads[c], ratio[c], 1e-9 * ratio[c]);
  EXPECT_DOUBLE_EQ(s.largest_class_spread, *std::max_element(ratio.begin(), ratio.end()));
  // Opposite sides are in one class, so their ratio is at most the class's spread.
  const auto opposite = QD::opposite_side_ratios(d, lengths);
  ASSERT_EQ(opposite.size(), d.number_of_rectangles());
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 2; ++k) {
      const double a = lengths[4 * r + k], b = lengths[4 * r + k + 2];
      const double expected = a > 0 && b > 0 ? (std::max)(a, b) / (std::min)(a, b) : 1.0;
      EXPECT_NEAR(opposite[r][k], expected, 1e-12 * expected);
      EXPECT_LE(opposite[r][k], s.class_spreads[d.side_class({r, k})] * (1 + 1e-12));
    }
  for(double w : {w_min, w_max}) {
    QD::Quad_domain copy = d;
    const QD::Domain_sizing at = QD::size_quad_domain(copy, lengths, w, w, 1, QD::Sizing_fit::lengths);
    EXPECT_GE(at.rounding_error, s.rounding_error);
  }
  // Total size tracks the target: halving the edge length doubles each size, roughly.
  const double total = std::accumulate(lengths.begin(), lengths.end(), 0.0);
  double sized = 0;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) sized += double(d.rectangle(r).size[k % 2]);
  std::cout << name << ": " << d.number_of_rectangles() << " rectangles, " << d.number_of_side_classes()
            << " side classes (lengths within a class up to " << s.largest_class_spread << " times apart), w = " << s.scale
            << ", rounding error " << s.rounding_error << "\n";
  EXPECT_GT(sized, 0.5 * total / edge_length);
  EXPECT_LT(sized, 2.0 * total / edge_length + 4.0 * double(d.number_of_rectangles()));

  // The shape fit: no class lengths fit the rectangles' aspects and sizes better (its
  // objective, re-derived here, at its best shift is at most that of the class means), and the
  // remesh's mean edge length is the measured one at w = 1: per rectangle of width W and height
  // H, about 2 a b edges of total length b W + a H for class lengths a and b.
  QD::Quad_domain shaped = d;
  const QD::Domain_sizing f = QD::size_quad_domain(shaped, lengths, w_min, w_max, 1001, QD::Sizing_fit::shapes);
  EXPECT_EQ(f.fit, QD::Sizing_fit::shapes);
  const double fitted = shape_objective(d, lengths, f.class_lengths), means = shape_objective(d, lengths, s.class_lengths);
  EXPECT_LE(fitted, means + 1e-6 * (1 + means));
  double along = 0, edges = 0;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r) {
    const double w = 0.5 * (lengths[4 * r] + lengths[4 * r + 2]), h = 0.5 * (lengths[4 * r + 1] + lengths[4 * r + 3]);
    if(!(w > 0 && h > 0)) continue;
    const double a = f.class_lengths[d.side_class({r, 0})], b = f.class_lengths[d.side_class({r, 1})];
    along += b * w + a * h;
    edges += 2 * a * b;
  }
  EXPECT_NEAR(along, edges, 1e-9 * edges);
  std::cout << name << ": shape fit objective " << fitted << " (class means: " << means << ")\n";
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
  for_each_generated_mesh([](const std::string& name, const Mesh& m) { check_mesh(name, m); });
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
  QD::make_twisted_cube(8, 1, m);
  // The separatrices of the cube but one: the two patches beside it merge into one with six corners.
  std::vector<std::vector<halfedge_descriptor>> chains;
  const Graph all = QD::extract_separatrix_graph(m);
  for(const auto& s : all.separatrices()) chains.push_back(s.halfedges);
  chains.erase(chains.begin());
  const Graph g(m, chains);
  ASSERT_LT(g.number_of_rectangular_patches(), g.number_of_patches());
  try {
    QD::make_quad_domain(g);
    FAIL() << "no exception";
  } catch(const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("is not a rectangle"), std::string::npos) << e.what();
  }
}

TEST(Quad_domain, ATorusWithoutSingularitiesIsOneRectangleGluedToItself)
{
  Mesh m;
  QD::make_helical_torus(12, 8, 0, {}, m);
  const Graph g = QD::extract_separatrix_graph(m);
  ASSERT_EQ(g.number_of_singular_nodes(), 0u);
  ASSERT_EQ(g.number_of_nodes(), 1u);
  EXPECT_EQ(g.node(0).kind, QD::Node_kind::anchor);
  EXPECT_EQ(g.number_of_arcs(), 2u);
  const QD::Quad_domain d = QD::make_quad_domain(g);
  ASSERT_EQ(d.number_of_rectangles(), 1u);
  EXPECT_EQ(d.node_valence(0), 4u);
  for(unsigned k = 0; k < 4; ++k) {
    EXPECT_EQ(d.rectangle(0).corners[k], 0u);
    EXPECT_EQ(d.glued({0, k}).rectangle, 0u);
    EXPECT_EQ(d.glued({0, k}).side, (k + 2) % 4); // opposite sides glued, by a translation
    EXPECT_EQ(d.quarter_turns({0, k}), 0u);
  }
  expect_consistent_domain("regular torus", m, g);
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

// The twisted cube 8/1 without its top face (the quads at odd positions below 2 n^2).
void make_open_box(Mesh& m)
{
  std::vector<std::size_t> top;
  for(std::size_t i = 1; i < 2 * 8 * 8; i += 2) top.push_back(i);
  QD::make_twisted_cube(8, 1, m);
  QD::remove_quads(top, m);
}

// Interpolation domains (Sec. 4.2): on every piece, the map to the chart and back is the
// identity; across every side shared inside a domain, both rectangles give the same chart
// point; a Vertex domain has as many pieces as its node has corners, and every one of them sends
// the corner to the chart's origin; a point inside a piece of a one-to-one domain comes back
// from the chart into its own rectangle. And every triangle of the initial parametrization is
// laid in a domain, unfolded.
void expect_consistent_interpolation_domains(const std::string& name, const Mesh& m)
{
  SCOPED_TRACE(name);
  const auto r = CGAL::simplify_quad_domain(m);
  ASSERT_TRUE(r.has_domain) << r.domain_error;
  const QD::Quad_domain& d = r.domain;
  const QD::Interpolation_domains domains(d);
  std::size_t vertex_domains = 0, checked = 0, round_trip = 0, homes = 0, sides = 0, seams = 0, corners = 0;
  for(std::size_t e = 0; e < domains.size(); ++e) {
    const QD::Interpolation_domain& E = domains[e];
    const std::size_t n = E.number_of_pieces();
    if(E.kind() == QD::Interpolation_domain::vertex) {
      ++vertex_domains;
      const std::size_t node = d.rectangle(E.piece(0).rectangle).corners[E.piece(0).anchor];
      EXPECT_EQ(n, d.node_valence(node));
      for(std::size_t i = 0; i < n; ++i) {
        const auto c = d.corner_point(E.piece(i).rectangle, E.piece(i).anchor);
        const auto x = E.to_chart(i, c[0], c[1]);
        corners += std::hypot(x[0], x[1]) > 1e-9 ? 1 : 0;
        EXPECT_EQ(d.rectangle(E.piece(i).rectangle).corners[E.piece(i).anchor], node);
      }
    }
    for(std::size_t i = 0; i < n; ++i) {
      const QD::Interpolation_domain::Piece& p = E.piece(i);
      const auto& size = d.rectangle(p.rectangle).size;
      for(double fu : {0.1, 0.37, 0.5, 0.93})
        for(double fv : {0.05, 0.4, 0.77}) {
          const double u = fu * double(size[0]), v = fv * double(size[1]);
          const auto x = E.to_chart(i, u, v);
          const auto back = E.from_chart(i, x);
          ++checked;
          round_trip += std::hypot(back[0] - u, back[1] - v) > 1e-9 * (1 + u + v) ? 1 : 0;
          if(E.is_injective()) {
            const QD::Domain_point q = E.from_chart(d, x);
            homes += q.rectangle == p.rectangle && std::hypot(q.u - u, q.v - v) <= 1e-9 * (1 + u + v) ? 0 : 1;
          }
        }
      // The sides shared inside the domain: the anchor side of an Edge domain's first piece;
      // between consecutive pieces of a Vertex domain, the side arriving at the corner.
      for(std::size_t j = 0; j < n; ++j) {
        unsigned k = 4;
        if(E.kind() == QD::Interpolation_domain::edge && i == 0 && j == 1) k = p.anchor;
        if(E.kind() == QD::Interpolation_domain::vertex && j == (i + 1) % n) k = (p.anchor + 3) % 4;
        if(k == 4) continue;
        ASSERT_EQ(d.glued({p.rectangle, k}).rectangle, E.piece(j).rectangle);
        const auto c0 = d.corner_point(p.rectangle, k), c1 = d.corner_point(p.rectangle, k + 1);
        for(double f : {0.0, 0.25, 0.5, 1.0}) {
          const double u = c0[0] + f * (c1[0] - c0[0]), v = c0[1] + f * (c1[1] - c0[1]);
          const auto q = d.across({p.rectangle, k}, u, v);
          const auto x = E.to_chart(i, u, v), y = E.to_chart(j, q[0], q[1]);
          ++sides;
          seams += std::hypot(x[0] - y[0], x[1] - y[1]) > 1e-9 * (1 + std::hypot(x[0], x[1])) ? 1 : 0;
        }
      }
    }
  }
  // A Vertex domain per node inside the mesh, an Edge domain per pair of glued sides: none at
  // the boundary.
  std::size_t interior_nodes = 0, glued_sides = 0, edge_domains = 0, edges_across_boundary = 0;
  for(std::size_t node = 0; node < d.number_of_nodes(); ++node) interior_nodes += d.is_boundary_node(node) ? 0 : 1;
  for(std::size_t rect = 0; rect < d.number_of_rectangles(); ++rect)
    for(unsigned k = 0; k < 4; ++k) {
      glued_sides += d.is_glued({rect, k}) ? 1 : 0;
      edges_across_boundary += !d.is_glued({rect, k}) && domains.edge_domain({rect, k}) != QD::Interpolation_domains::none ? 1 : 0;
    }
  for(std::size_t e = 0; e < domains.size(); ++e) edge_domains += domains[e].kind() == QD::Interpolation_domain::edge ? 1 : 0;
  EXPECT_EQ(vertex_domains, interior_nodes);
  EXPECT_EQ(2 * edge_domains, glued_sides);
  EXPECT_EQ(edges_across_boundary, 0u);
  EXPECT_EQ(d.has_boundary(), glued_sides < 4 * d.number_of_rectangles());
  EXPECT_EQ(round_trip, 0u) << "of " << checked;
  EXPECT_EQ(homes, 0u);
  EXPECT_EQ(seams, 0u) << "of " << sides;
  EXPECT_EQ(corners, 0u);
  EXPECT_GT(sides, 0u);
  // The partitions of the smoothing (Sec. 4.4): each rectangle in one domain that has it; the
  // choice greedy in kind order (a one-to-one Vertex domain left out overlaps a chosen Vertex
  // domain; an Edge domain left out overlaps a chosen Vertex or Edge domain); and, as the node
  // longest on a boundary goes first, every one-to-one Vertex domain chosen within as many
  // passes as there are of them.
  QD::internal::Domain_partitioner partitioner(domains);
  std::size_t injective_vertex = 0;
  for(std::size_t e = 0; e < domains.size(); ++e)
    injective_vertex += domains[e].kind() == QD::Interpolation_domain::vertex && domains[e].is_injective() ? 1 : 0;
  std::vector<char> ever(domains.size(), 0);
  std::size_t misplaced = 0, not_greedy = 0;
  for(std::size_t pass = 0; pass < (std::max)(injective_vertex, std::size_t(1)); ++pass) {
    std::array<std::size_t, 3> kinds;
    const std::vector<std::size_t> of = partitioner.next(pass, kinds);
    std::vector<char> chosen(domains.size(), 0);
    for(std::size_t rect = 0; rect < d.number_of_rectangles(); ++rect) {
      misplaced += of[rect] < domains.size() && domains[of[rect]].contains(rect) ? 0 : 1;
      if(of[rect] < domains.size()) chosen[of[rect]] = ever[of[rect]] = 1;
    }
    std::array<std::size_t, 3> counted{{0, 0, 0}};
    for(std::size_t e = 0; e < domains.size(); ++e) {
      counted[std::size_t(domains[e].kind())] += chosen[e];
      if(chosen[e] || !domains[e].is_injective() || domains[e].kind() == QD::Interpolation_domain::face) continue;
      bool blocked = false;
      for(std::size_t i = 0; i < domains[e].number_of_pieces(); ++i) {
        const std::size_t owner = of[domains[e].piece(i).rectangle];
        blocked = blocked || int(domains[owner].kind()) >= int(domains[e].kind());
      }
      not_greedy += blocked ? 0 : 1;
    }
    EXPECT_EQ(counted[2], kinds[0]);
    EXPECT_EQ(counted[1], kinds[1]);
    EXPECT_EQ(counted[0], kinds[2]);
  }
  std::size_t never = 0;
  for(std::size_t e = 0; e < domains.size(); ++e)
    never += domains[e].kind() == QD::Interpolation_domain::vertex && domains[e].is_injective() && !ever[e] ? 1 : 0;
  EXPECT_EQ(misplaced, 0u);
  EXPECT_EQ(not_greedy, 0u);
  EXPECT_EQ(never, 0u) << "of " << injective_vertex;
  // The initial parametrization: every triangle laid, none folded (those with three corners on
  // one side, at a turn of a separatrix, lie flat on it).
  const QD::Quad_domain_parametrization initial = QD::parametrize_over_quad_domain(r.simplified_graph, d);
  const auto counts = laid_folded_and_flat(domains, initial);
  EXPECT_EQ(counts[0], 0u);
  EXPECT_EQ(counts[1], 0u);
  EXPECT_TRUE(initial.fallback_rectangles.empty()); // mean value coordinates, on these smooth meshes
  std::cout << name << ": " << domains.size() << " interpolation domains, " << checked << " round trips, " << sides
            << " side points, " << initial.triangles.size() << " triangles laid\n";
}

TEST(Interpolation_domain, MapsInvertAndAgreeAlongSharedSides)
{
  for_each_generated_mesh([](const std::string& name, const Mesh& m) {
    if(QD::extract_separatrix_graph(m).number_of_singular_nodes() > 0) expect_consistent_interpolation_domains(name, m);
  });
  Mesh open;
  QD::make_quad_grid(8, 6, {{2, 2}, {5, 3}}, open);
  expect_consistent_interpolation_domains("grid 8x6, two holes", open);
  make_open_box(open);
  expect_consistent_interpolation_domains("twisted cube 8/1, open box", open);
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* file : {"fandisk_quad.off", "fertility_quad.off", "holes3_quad.obj"}) {
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(dir + "/" + file, m).has_errors());
    expect_consistent_interpolation_domains(file, m);
  }
}


TEST(Remesh, ValidOnGeneratedMeshes)
{
  for_each_generated_mesh([](const std::string& name, const Mesh& m) {
    for(double edge_factor : {1.0, 0.5})
      EXPECT_EQ(expect_valid_remesh(name, m, edge_factor).quality.folded_quads, 0u) << name << ", edge factor " << edge_factor;
  });
}

// Every boundary vertex of the input stays on an unglued side of its rectangle or at a corner
// at a boundary node (whose rectangle there may have glued sides only): none is mapped inside,
// none across the boundary.
std::size_t boundary_vertices_off_their_sides(const Mesh& m, const QD::Quad_domain_result<Mesh>& r,
                                              const std::vector<QD::Domain_point>& points)
{
  std::size_t off = 0;
  for(auto v : m.vertices()) {
    if(!CGAL::is_border(v, m)) continue;
    const QD::Domain_point& p = points[std::size_t(v)];
    bool on_side = false;
    for(unsigned k = 0; k < 4; ++k) {
      const auto corner = r.domain.corner_point(p.rectangle, k);
      on_side = on_side || (r.domain.is_boundary_node(r.domain.rectangle(p.rectangle).corners[k]) &&
                            std::hypot(p.u - corner[0], p.v - corner[1]) < 1e-9);
      on_side = on_side || (!r.domain.is_glued({p.rectangle, k}) &&
                            std::abs(QD::Interpolation_domain::beyond(r.domain, p.rectangle, k, {{p.u, p.v}})) < 1e-9);
    }
    off += on_side ? 0 : 1;
  }
  return off;
}

// Meshes with boundaries through the whole of Sec. 4: unglued sides on the boundary, the
// remesh's boundary on the input's, and every invariant of the closed case.
Remesh_check expect_valid_open_remesh(const std::string& name, const Mesh& m)
{
  EXPECT_FALSE(CGAL::is_closed(m)) << name;
  std::vector<QD::Domain_point> points;
  const auto r = run_pipeline(m, 1.0, points);
  EXPECT_TRUE(r.has_domain) << name << ": " << r.domain_error;
  if(!r.has_domain) return Remesh_check();
  std::size_t unglued = 0;
  for(std::size_t i = 0; i < r.domain.number_of_rectangles(); ++i)
    for(unsigned k = 0; k < 4; ++k) unglued += r.domain.is_glued({i, k}) ? 0 : 1;
  EXPECT_GT(unglued, 0u) << name;
  EXPECT_EQ(boundary_vertices_off_their_sides(m, r, points), 0u) << name;
  const Remesh_check c = expect_valid_result(name, m, r, points);
  EXPECT_EQ(c.quality.folded_quads, 0u) << name;
  return c;
}

TEST(Remesh, ValidOnMeshesWithBoundaries)
{
  // Flat grids of unit quads, remeshed at their edge length: their own quads again (the sizing
  // measures every rectangle, also those one unit wide).
  Mesh m;
  QD::make_quad_grid(5, 5, {{2, 2}}, m);
  EXPECT_EQ(expect_valid_open_remesh("grid 5x5, one hole", m).faces, 24u);
  QD::make_quad_grid(8, 6, {{2, 2}, {5, 3}}, m);
  EXPECT_EQ(expect_valid_open_remesh("grid 8x6, two holes", m).faces, 46u);
  QD::make_quad_grid(6, 1, {}, m);
  EXPECT_EQ(expect_valid_open_remesh("strip 6x1", m).faces, 6u);
  EXPECT_EQ(CGAL::simplify_quad_domain(m).domain.number_of_rectangles(), 1u); // all of it on the boundary
  // The twisted cube without its top face, and without one quad of its bottom face.
  make_open_box(m);
  expect_valid_open_remesh("twisted cube 8/1, open box", m);
  QD::make_twisted_cube(8, 1, m);
  QD::remove_quads({2 * (3 * 8 + 3)}, m);
  expect_valid_open_remesh("twisted cube 8/1, one quad removed", m);
}

// Tori without singular vertices cut along a loop (a strip of quads removed): a cylinder whose
// two boundary loops have no singular vertex. The anchor of the first one sends a separatrix
// across, and the cylinder becomes one rectangle glued to itself along that separatrix.
TEST(Remesh, ValidOnToriCutAlongALoop)
{
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("torus grid 24 x 16 cut along a loop", Mesh());
  QD::make_helical_torus(24, 16, 0, {}, meshes.back().second);
  const std::string dir = shared_quad_dir();
  if(!dir.empty()) {
    meshes.emplace_back("torus_regular cut along a loop", Mesh());
    ASSERT_FALSE(QD::read_quad_mesh(dir + "/torus_regular_quad.off", meshes.back().second).has_errors());
  }
  for(auto& [name, m] : meshes) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(remove_quad_strip(m, 0));
    ASSERT_EQ(boundary_loops(m), 2u);
    const Graph g = QD::extract_separatrix_graph(m);
    EXPECT_EQ(g.number_of_singular_nodes(), 0u);
    EXPECT_EQ(g.number_of_anchors(), 1u);
    EXPECT_EQ(g.number_of_patches(), 1u);
    EXPECT_EQ(g.number_of_rectangular_patches(), 1u);
    EXPECT_EQ(check_graph(m, g), 1u);
    const Remesh_check c = expect_valid_open_remesh(name, m);
    EXPECT_GT(c.faces, 0u);
  }
}

// A shared mesh cut open by two holes, the rings of faces around two regular vertices.
TEST(Remesh, ValidOnASharedMeshCutOpen)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fertility_quad.off", m).has_errors());
  ASSERT_TRUE(cut_two_holes(m));
  ASSERT_EQ(boundary_loops(m), 2u);
  expect_valid_open_remesh("fertility, two holes", m);
}

// A budget that runs out mid-cycle leaves the last consistent graph: the pipeline still ends
// with a valid layout and remesh, and says which budget stopped it.
TEST(Remesh, ATinyBudgetStillGivesAValidLayout)
{
  for_each_generated_mesh([](const std::string& name, const Mesh& m) {
    const std::size_t full = QD::extract_separatrix_graph(m).number_of_patches();
    for(std::size_t budget : {1, 5}) {
      std::vector<QD::Domain_point> points(m.number_of_vertices());
      const auto r = CGAL::simplify_quad_domain(
          m, QD::parameters::max_moves(budget).vertex_domain_point_map(CGAL::make_property_map(points)));
      EXPECT_TRUE(r.simplification.budget_exhausted);
      EXPECT_EQ(r.simplification.exhausted_budget, QD::Budget::max_moves);
      EXPECT_LE(r.simplification.moves, budget);
      EXPECT_LE(r.after.patches, full);
      expect_valid_result(name + ", max_moves " + std::to_string(budget), m, r, points);
    }
    std::vector<QD::Domain_point> points(m.number_of_vertices());
    const auto r = CGAL::simplify_quad_domain(
        m, QD::parameters::time_limit(0.0).vertex_domain_point_map(CGAL::make_property_map(points)));
    EXPECT_EQ(r.simplification.exhausted_budget, QD::Budget::time_limit);
    EXPECT_EQ(r.after.patches, full); // nothing done: the input's layout is remeshed
    expect_valid_result(name + ", time_limit 0", m, r, points);
  });
}

TEST(Remesh, HalvingTheEdgeLengthQuadruplesTheQuads)
{
  Mesh m;
  QD::make_twisted_cube(16, 3, m);
  const Remesh_check coarse = expect_valid_remesh("twisted cube 16/3, coarse", m, 2.0);
  const Remesh_check fine = expect_valid_remesh("twisted cube 16/3, fine", m, 1.0);
  ASSERT_GT(coarse.faces, 0u);
  const double ratio = double(fine.faces) / double(coarse.faces);
  EXPECT_GT(ratio, 2.5);
  EXPECT_LT(ratio, 6.0);
}

// Crease edges whose two vertices lie within 0.05 units of the border of their rectangles.
std::size_t creases_on_sides(const Mesh& m, const Crease_map& creases, const QD::Quad_domain& d,
                             const std::vector<QD::Domain_point>& points)
{
  auto border = [&](const QD::Domain_point& p) {
    const auto& size = d.rectangle(p.rectangle).size;
    return (std::min)({p.u, p.v, double(size[0]) - p.u, double(size[1]) - p.v});
  };
  std::size_t n = 0;
  for(auto e : m.edges())
    if(creases[e] && border(points[std::size_t(m.source(m.halfedge(e)))]) < 0.05 && border(points[std::size_t(m.target(m.halfedge(e)))]) < 0.05) ++n;
  return n;
}

// Sec. 4.5: on the twisted cube the simplified graph keeps none of the cube's edges (its
// separatrices wind around them); snapping pulls most of those creases back onto sides of the
// domain, with the remesh nearer the surface for it, and keeps every property of the remesh.
TEST(Remesh, SnappingPullsLostCreasesOntoSides)
{
  Mesh m;
  QD::make_twisted_cube(16, 3, m);
  Crease_map creases = m.add_property_map<edge_descriptor, bool>("e:crease", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 60, creases);
  std::size_t crease_edges = 0;
  for(auto e : m.edges()) crease_edges += creases[e] ? 1 : 0;
  ASSERT_GT(crease_edges, 100u);

  std::vector<QD::Domain_point> points;
  const auto plain = run_pipeline(m, 1.0, points);
  ASSERT_TRUE(plain.has_domain);
  const std::size_t before = creases_on_sides(m, creases, plain.domain, points);
  EXPECT_EQ(plain.smoothing.snapped_edges, 0u);

  const auto snapped = run_pipeline(m, 1.0, points, &creases);
  ASSERT_TRUE(snapped.has_domain);
  EXPECT_EQ(snapped.domain.number_of_rectangles(), plain.domain.number_of_rectangles()); // the same graph
  const std::size_t after = creases_on_sides(m, creases, snapped.domain, points);
  std::cout << "twisted cube: " << crease_edges << " crease edges, " << before << " on sides without snapping, " << after
            << " with (" << snapped.smoothing.snapped_edges << " matched)\n";
  EXPECT_LT(double(before), 0.1 * double(crease_edges));
  EXPECT_GT(double(after), 0.7 * double(crease_edges));
  EXPECT_GT(snapped.smoothing.snapped_edges, after / 2);

  const Remesh_check without = expect_valid_remesh("twisted cube, creases not snapped", m);
  const Remesh_check with = expect_valid_remesh("twisted cube, creases snapped", m, 1.0, &creases);
  EXPECT_LT(with.max, without.max);
  EXPECT_LT(with.rms, without.rms);
}

// The shared meshes, one test each (the largest take a minute at half the edge length).
std::vector<std::string> shared_mesh_names()
{
  std::vector<std::string> names;
  const std::string dir = ::quad_domains_test::shared_quad_dir();
  if(!dir.empty())
    for(const auto& file : sorted_files(dir)) names.push_back(file.filename().string());
  if(names.empty()) names.push_back(""); // one test, which skips (or fails in CI)
  return names;
}

class Remesh_shared_mesh : public ::testing::TestWithParam<std::string>
{};

// Every property of the remesh, at the default density and at half the edge length (about four
// times the quads).
TEST_P(Remesh_shared_mesh, ValidAtTwoDensities)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  const std::string name = GetParam();
  const std::string file = (std::filesystem::path(dir) / name).string();
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(file, m).has_errors());
  const Remesh_check c = expect_valid_remesh(name, m);
  EXPECT_LE(c.rms, 0.005) << file;
  // Open (issues 4 and 17): with default settings the pipeline knows no crease, and fandisk's
  // quads cut its sharp corners and fillets, 3.4 % of the diagonal away at most from the remesh
  // (2.9 % with Sizing_fit::lengths; measured both ways over the faces the largest distance is
  // 8.9 % with shapes and 9.5 % with lengths); given its creases (below) it meets 2 %.
  EXPECT_LE(c.max, name == "fandisk_quad.off" ? 0.035 : 0.02) << file;
  if(name == "fandisk_quad.off") {
    Crease_map creases = m.add_property_map<edge_descriptor, bool>("e:crease", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30, creases);
    const Remesh_check frozen = expect_valid_remesh(name + ", creases frozen", m, 1.0, &creases, QD::Feature_handling::freeze);
    EXPECT_LE(frozen.rms, 0.005);
    EXPECT_LE(frozen.max, 0.02);
    EXPECT_LE(frozen.quality.angle_deviation_deg, 10.0);
    EXPECT_GE(frozen.quality.edge_ratio, 0.60);
    m.remove_property_map(creases);
  }
  EXPECT_EQ(c.quality.folded_quads, 0u) << file;
  // The paper's Table 1: 3.7 to 10.2 degrees, 0.60 to 0.70.
  EXPECT_LE(c.quality.angle_deviation_deg, 10.0) << file;
  EXPECT_GE(c.quality.edge_ratio, 0.60) << file;

  const Remesh_check fine = expect_valid_remesh(name + ", half the edge length", m, 0.5);
  ASSERT_GT(c.faces, 0u);
  const double ratio = double(fine.faces) / double(c.faces);
  EXPECT_GT(ratio, 2.5) << file;
  EXPECT_LT(ratio, 6.0) << file;
  EXPECT_EQ(fine.quality.folded_quads, 0u) << file;
  EXPECT_LE(fine.quality.angle_deviation_deg, 10.0) << file;
  EXPECT_GE(fine.quality.edge_ratio, 0.60) << file;
  EXPECT_LE(fine.rms, 0.005) << file;
  // Open (issue 4), as above: here 2.9 % away at most.
  EXPECT_LE(fine.max, name == "fandisk_quad.off" ? 0.03 : 0.02) << file;
}

INSTANTIATE_TEST_SUITE_P(Remesh, Remesh_shared_mesh, ::testing::ValuesIn(shared_mesh_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param.empty() ? "no_shared_data" : info.param;
                           for(char& c : s)
                             if(!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return s;
                         });

// Where the map stretches unevenly within a unit square, four samples at integer points can
// make a folded quad; the remesh then moves samples of such quads a little, on the surface. The
// helical torus's domain has rectangles whose opposite sides are 10 and 1 mean edges long.
TEST(Remesh, UnfoldingMovesSamplesOnTheSurface)
{
  Mesh m;
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m);
  const auto at_integers = CGAL::simplify_quad_domain(m, QD::parameters::unfold_quads(false));
  const auto unfolded = CGAL::simplify_quad_domain(m);
  ASSERT_TRUE(at_integers.has_domain && unfolded.has_domain);
  EXPECT_GT(at_integers.remesh_quality.folded_quads, 0u);
  EXPECT_EQ(at_integers.remeshing.moved_samples, 0u);
  EXPECT_EQ(unfolded.remesh_quality.folded_quads, 0u);
  EXPECT_GT(unfolded.remeshing.moved_samples, 0u);
  std::cout << "helical torus: " << at_integers.remesh_quality.folded_quads << " folded quads at integer points, "
            << unfolded.remesh_quality.folded_quads << " after moving " << unfolded.remeshing.moved_samples << " samples\n";

  // The same quads, on the same vertices; only the moved ones elsewhere, and all on the surface.
  const Mesh& a = at_integers.remesh;
  const Mesh& b = unfolded.remesh;
  ASSERT_EQ(a.number_of_vertices(), b.number_of_vertices());
  ASSERT_EQ(a.number_of_faces(), b.number_of_faces());
  std::size_t other_quads = 0;
  for(auto f : a.faces()) {
    std::vector<std::size_t> x, y;
    for(auto v : CGAL::vertices_around_face(a.halfedge(f), a)) x.push_back(std::size_t(v));
    for(auto v : CGAL::vertices_around_face(b.halfedge(f), b)) y.push_back(std::size_t(v));
    other_quads += x == y ? 0 : 1;
  }
  EXPECT_EQ(other_quads, 0u);
  std::size_t moved = 0;
  for(auto v : a.vertices()) moved += a.point(v) == b.point(v) ? 0 : 1;
  EXPECT_EQ(moved, unfolded.remeshing.moved_samples);
  // On the triangles of M (each quad split along the diagonal the parametrization used).
  const auto by_index = unfolded.simplified_graph.indices().vertices_by_index(m);
  std::vector<K::Triangle_3> surface;
  for(const auto& t : unfolded.parametrization.triangles)
    surface.emplace_back(m.point(by_index[t.vertices[0]]), m.point(by_index[t.vertices[1]]), m.point(by_index[t.vertices[2]]));
  double farthest = 0;
  for(auto v : b.vertices()) {
    double nearest = std::numeric_limits<double>::infinity();
    for(const auto& t : surface) nearest = (std::min)(nearest, CGAL::squared_distance(b.point(v), t));
    farthest = (std::max)(farthest, std::sqrt(nearest));
  }
  EXPECT_LT(farthest, 1e-9 * mean_edge_length(m));
}

// A sample near two singular corners is taken from the Vertex domain of the nearer one. The
// cube's rectangles, a few units wide at four times the mean edge length, have singular
// corners at all four corners, several of them within the preference radius of a point.
TEST(Remesh, SamplesNearTwoSingularCornersUseTheNearerCornersChart)
{
  Mesh m;
  QD::make_twisted_cube(8, 1, m);
  const auto r = CGAL::simplify_quad_domain(m, QD::parameters::target_edge_length(4 * mean_edge_length(m)));
  ASSERT_TRUE(r.has_domain) << r.domain_error;
  const QD::Quad_domain& d = r.domain;
  const QD::Interpolation_domains domains(d);
  const QD::internal::Parametrization_locator locator(domains, r.parametrization);
  std::size_t checked = 0, contested = 0;
  for(std::size_t i = 0; i < d.number_of_rectangles(); ++i) {
    const auto& size = d.rectangle(i).size;
    for(double u = 0.25; u < double(size[0]); u += 0.5)
      for(double v = 0.25; v < double(size[1]); v += 0.5) {
        // The singular corners within the radius, nearest first.
        std::vector<std::pair<double, std::size_t>> near;
        for(unsigned k = 0; k < 4; ++k) {
          const std::size_t node = d.rectangle(i).corners[k];
          if(d.node_valence(node) == 4 || d.is_boundary_node(node)) continue;
          if(!domains[domains.vertex_domain(node)].is_injective()) continue; // no chart to take samples from
          const auto c = d.corner_point(i, k);
          const double dist = std::hypot(u - c[0], v - c[1]);
          if(dist <= locator.preference_radius()) near.push_back({dist, domains.vertex_domain(node)});
        }
        std::sort(near.begin(), near.end());
        if(near.empty() || (near.size() > 1 && near[0].first == near[1].first)) continue; // no choice, or a tie
        contested += near.size() > 1 ? 1 : 0;
        EXPECT_EQ(locator.preferred_domain(i, u, v), near[0].second) << "rectangle " << i << " at " << u << ", " << v;
        ++checked;
      }
  }
  EXPECT_GT(contested, 0u); // points near two singular corners were met
  std::cout << "cube at 4x the edge length: " << checked << " points near singular corners, " << contested
            << " near two or more\n";
}

// A quad bent over both diagonals (a saddle pulled up at two opposite corners) has all its
// corners turned along its normal, yet is a bow tie: the unfolding's margin sees it.
TEST(Remesh, TheFoldMarginSeesBowTiesThatTurnWell)
{
  const std::array<K::Point_3, 4> saddle{{{1, 0, 0}, {0, 1, 2}, {-1, 0, 0}, {0, -1, 2}}};
  EXPECT_TRUE(QD::internal::is_bow_tie(saddle));
  EXPECT_GT(QD::internal::quad_corner_turn(saddle), 0);
  EXPECT_LE(QD::internal::quad_fold_margin(saddle), 0);
  const std::array<K::Point_3, 4> square{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}};
  EXPECT_DOUBLE_EQ(QD::internal::quad_fold_margin(square), 1);
}

// On a fully crossed QuadriFlow mesh, the input's own layout has one quad per patch: every
// sample of the remesh is a corner, and the input's bow ties come back unless the crossings
// move. They do, and fold nothing in the domain.
TEST(Remesh, UnfoldingUntiesTheInputsBowTiesAtCrossings)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  const std::string file = (std::filesystem::path(dir) / ".." / "wild" / "cheburashka_qf1500_quad.obj").string();
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(file, m).has_errors()) << file;
  const auto at_integers = CGAL::simplify_quad_domain(m, QD::parameters::max_moves(0).unfold_quads(false));
  const auto unfolded = CGAL::simplify_quad_domain(m, QD::parameters::max_moves(0));
  ASSERT_TRUE(at_integers.has_domain && unfolded.has_domain);
  EXPECT_GT(QD::measure_quad_mesh(m).bow_ties, 0u);
  EXPECT_GT(at_integers.remesh_quality.bow_ties, 0u);
  EXPECT_EQ(unfolded.remesh_quality.bow_ties, 0u);
  EXPECT_EQ(unfolded.remeshing.folded_in_domain, 0u);
  // Only crossings can move where every sample is a corner.
  std::size_t moved_crossings = 0;
  for(std::size_t n = 0; n < unfolded.simplified_graph.number_of_nodes(); ++n) {
    const auto v = Mesh::Vertex_index(Mesh::size_type(n)); // the remesh's vertices start with one per node
    if(at_integers.remesh.point(v) == unfolded.remesh.point(v)) continue;
    EXPECT_EQ(unfolded.simplified_graph.node(n).kind, QD::Node_kind::crossing);
    ++moved_crossings;
  }
  EXPECT_GT(moved_crossings, 0u);
  std::cout << "cheburashka_qf1500: " << at_integers.remesh_quality.bow_ties << " bow ties at integer points, "
            << unfolded.remesh_quality.bow_ties << " after moving " << moved_crossings << " crossings\n";
}

TEST(Remesh, ToolWritesDomainParametrizationAndRemesh)
{
  const auto dir = fresh_dir("remesh_tool");
  Mesh m;
  QD::make_twisted_cube(8, 1, m);
  const auto input = dir / "cube.off";
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(input.string(), m));
  const auto out = dir / "out";
  const Tool_result t = run_tool("simplify " + input.string() + " -o " + out.string() + " --quiet --edge-length 0.5");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  Mesh remesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh((out / "remesh.obj").string(), remesh));
  EXPECT_TRUE(CGAL::is_quad_mesh(remesh));
  EXPECT_TRUE(CGAL::is_closed(remesh));
  std::ifstream csv(out / "parametrization.csv");
  std::size_t lines = 0;
  for(std::string line; std::getline(csv, line);) ++lines;
  EXPECT_EQ(lines, m.number_of_vertices() + 1);
  const std::string domain = slurp(out / "domain.json");
  EXPECT_NE(domain.find("\"rectangles\""), std::string::npos);
  const std::string summary = slurp(out / "summary.json");
  EXPECT_NE(summary.find("\"remesh\": {\"vertices\": " + std::to_string(remesh.number_of_vertices())), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"moved_samples\": "), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"unmapped_samples\": "), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"largest_opposite_side_ratio\": "), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"largest_edge_count_spread\": "), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"budget_doublings\": 0"), std::string::npos) << summary;
  EXPECT_NE(domain.find("\"opposite_side_ratios\": ["), std::string::npos);
  EXPECT_NE(domain.find("\"spread\": "), std::string::npos);
  EXPECT_NE(run_tool("simplify " + input.string() + " -o " + out.string() + " --edge-length 0").exit_code, 0);

  // Into the same folder, the belt of a cube (an annulus between two boundary loops without
  // singular vertices): the anchor of one loop cuts it open into one rectangle, whose outputs
  // replace the earlier run's.
  Mesh grid;
  QD::make_twisted_cube(8, 0, grid);
  std::vector<std::size_t> top_and_bottom(2 * 8 * 8);
  std::iota(top_and_bottom.begin(), top_and_bottom.end(), std::size_t(0));
  QD::remove_quads(top_and_bottom, grid);
  const auto holed = dir / "belt.off";
  ASSERT_TRUE(CGAL::IO::write_polygon_mesh(holed.string(), grid));
  const Tool_result belt = run_tool("simplify " + holed.string() + " -o " + out.string() + " --quiet");
  ASSERT_EQ(belt.exit_code, 0) << belt.err;
  EXPECT_NE(belt.out.find("domain: 1 rectangles"), std::string::npos) << belt.out;
  EXPECT_NE(slurp(out / "summary.json").find("\"rectangles\": 1,"), std::string::npos);
  Mesh belt_remesh;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh((out / "remesh.obj").string(), belt_remesh));
  EXPECT_TRUE(CGAL::is_quad_mesh(belt_remesh));
  EXPECT_EQ(boundary_loops(belt_remesh), 2u);
  EXPECT_TRUE(t.err.empty()) << t.err; // --quiet

  // Without --quiet: the smoothing's progress on stderr (the first pass of each run at least),
  // and the seconds of every stage in the final table.
  const Tool_result loud = run_tool("simplify " + input.string() + " -o " + out.string());
  ASSERT_EQ(loud.exit_code, 0) << loud.err;
  EXPECT_NE(loud.err.find("smooth (first): pass 1 of at most 50, energy "), std::string::npos) << loud.err;
  EXPECT_NE(loud.err.find("smooth (after resizing): pass 1 of at most 50, energy "), std::string::npos) << loud.err;
  EXPECT_NE(loud.out.find("seconds: extraction "), std::string::npos) << loud.out;
  EXPECT_NE(loud.out.find(", parametrization "), std::string::npos) << loud.out;
}

// A degenerate corner of the input (an interior vertex whose neighbours all sit on it) gives
// mean value coordinates no meaning there; its rectangle falls back to Tutte's barycentric map,
// which depends on the connectivity alone, and no triangle folds or lies flat.
TEST(Parametrization, FallsBackToTutteWhereMeanValueCoordinatesFail)
{
  Mesh m;
  QD::make_quad_grid(8, 8, {{2, 5}}, m); // with a hole, so that there are separatrices
  const Graph g = QD::extract_separatrix_graph(m);
  // A regular vertex inside a patch, and one of its neighbours.
  Mesh::Vertex_index inside;
  for(auto v : m.vertices()) {
    bool on_arc = false;
    for(auto h : CGAL::halfedges_around_target(v, m)) on_arc = on_arc || g.arc_of_halfedge(h) != QD::Quad_domain::none;
    if(!on_arc && !CGAL::is_border(v, m) && m.degree(v) == 4) {
      inside = v;
      break;
    }
  }
  ASSERT_NE(inside, Mesh::null_vertex());
  for(auto w : CGAL::vertices_around_target(inside, m)) m.point(w) = m.point(inside); // a star of zero size
  const Graph moved = QD::extract_separatrix_graph(m);
  QD::Quad_domain d = QD::make_quad_domain(moved);
  QD::size_quad_domain(d, QD::surface_side_lengths(d, moved), 1.0, 1.0);
  // Every patch of this unsimplified layout is a grid: mapped by mean value coordinates here.
  const QD::Quad_domain_parametrization p = QD::parametrize_over_quad_domain(moved, d, QD::parameters::grid_patches(false));
  EXPECT_EQ(p.fallback_rectangles.size(), 1u);
  EXPECT_TRUE(p.grid_rectangles.empty());
  const auto counts = laid_folded_and_flat(QD::Interpolation_domains(d), p);
  EXPECT_EQ(counts[0], 0u);
  EXPECT_EQ(counts[1], 0u);
  EXPECT_EQ(counts[2], 0u);
}

// Two artist meshes of the wild corpus on which the initial parametrization failed (CGAL's
// iterative solver did not converge, and its message said "no one-to-one mapping"): their own
// layout, patch by patch, now maps with no folded or flat triangle (the input's separatrices
// do not turn).
TEST(Parametrization, WildMeshesThatFailedMapEveryPatch)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* name : {"donkey_quad.obj", "snail_quad.obj"}) {
    SCOPED_TRACE(name);
    const std::string file = (std::filesystem::path(dir) / ".." / "wild" / name).string();
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(file, m).has_errors()) << file;
    const Graph g = QD::extract_separatrix_graph(m);
    QD::Quad_domain d = QD::make_quad_domain(g);
    const double l = mean_edge_length(m);
    QD::size_quad_domain(d, QD::surface_side_lengths(d, g), 1 / (1.1 * l), 1.1 / l);
    QD::Quad_domain_parametrization p;
    // By mean value coordinates, not by the patches' grids.
    ASSERT_NO_THROW(p = QD::parametrize_over_quad_domain(g, d, QD::parameters::grid_patches(false)));
    const auto counts = laid_folded_and_flat(QD::Interpolation_domains(d), p);
    EXPECT_EQ(counts[0], 0u);
    EXPECT_EQ(counts[1], 0u);
    EXPECT_EQ(counts[2], 0u);
    std::cout << name << ": " << d.number_of_rectangles() << " rectangles, " << p.fallback_rectangles.size()
              << " mapped by Tutte's map\n";
  }
}

// The second sizing (Sec. 4.6) measures a rectangle by the triangles mapped into it alone; one
// that none lies in (a one-unit-wide strip) takes the mean of its classes' measured sides
// instead of counting 0 in their means, so the remesh keeps the target density. On capybara's
// simplified layout most rectangles are so; with the zeros the second sizing made 2200 quads
// where the first made 4602, and the remesh's edges came out 1.49 times the target.
TEST(Sizing, UnmeasuredRectanglesTakeTheirClassesMeans)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  const std::string file = (std::filesystem::path(dir) / ".." / "wild" / "capybara_quad.obj").string();
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(file, m).has_errors()) << file;
  const double l = mean_edge_length(m);
  const auto r = CGAL::simplify_quad_domain(m, QD::parameters::target_edge_length(l));
  ASSERT_TRUE(r.has_domain) << r.domain_error;
  const std::vector<double> measured = QD::parametrized_side_lengths(r.domain, r.parametrization, r.simplified_graph);
  std::size_t zero = 0;
  for(double x : measured) zero += x > 0 ? 0 : 1;
  EXPECT_EQ(zero, 0u);
  // Against the first sizing, from the arcs on the surface.
  QD::Quad_domain first = QD::make_quad_domain(r.simplified_graph);
  const auto interval = QD::scale_interval_for_edge_length(l);
  QD::size_quad_domain(first, QD::surface_side_lengths(first, r.simplified_graph), interval.first, interval.second, 1001,
                       r.sizing.fit);
  std::size_t first_quads = 0;
  for(std::size_t i = 0; i < first.number_of_rectangles(); ++i) first_quads += first.rectangle(i).size[0] * first.rectangle(i).size[1];
  const double quads = double(r.remesh.number_of_faces());
  EXPECT_GT(quads, 0.75 * double(first_quads));
  EXPECT_LT(quads, 1.33 * double(first_quads));
  const double ratio = mean_edge_length(r.remesh) / l;
  EXPECT_GT(ratio, 0.75);
  EXPECT_LT(ratio, 1.33);
  std::cout << "capybara: " << r.domain.number_of_rectangles() << " rectangles; first sizing " << first_quads
            << " quads, remesh " << r.remesh.number_of_faces() << " quads, mean edge " << ratio << " times the target\n";
}

// The quads of the rectangles `listed` whose four corners, taken in the rectangle of their
// patch, are not an axis-aligned rectangle there, as a grid map makes each quad.
std::size_t quads_off_grid(const Graph& g, const QD::Quad_domain& d, const QD::Quad_domain_parametrization& p,
                           const std::set<std::size_t>& listed)
{
  const QD::Interpolation_domains domains(d);
  std::map<std::size_t, std::size_t> rectangle_of_patch;
  for(std::size_t r = 0; r < d.number_of_rectangles(); ++r) rectangle_of_patch[d.rectangle(r).patch] = r;
  const Mesh& m = g.mesh();
  std::size_t off = 0;
  for(auto f : m.faces()) {
    const std::size_t r = rectangle_of_patch.at(g.patch_of_face(f));
    if(listed.count(r) == 0) continue;
    std::vector<QD::Domain_point> q;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m))
      for(const QD::Domain_point& e : domains.equivalents(p.vertex_points[g.indices()(v)]))
        if(e.rectangle == r) q.push_back(e);
    if(q.size() != 4) { // a corner twice in its own rectangle (glued to itself): not judged
      continue;
    }
    const double eps = 1e-9 * double(1 + std::max(d.rectangle(r).size[0], d.rectangle(r).size[1]));
    auto same = [eps](double a, double b) { return std::abs(a - b) <= eps; };
    const bool u_first = same(q[0].v, q[1].v) && same(q[2].v, q[3].v) && same(q[1].u, q[2].u) && same(q[3].u, q[0].u);
    const bool v_first = same(q[0].u, q[1].u) && same(q[2].u, q[3].u) && same(q[1].v, q[2].v) && same(q[3].v, q[0].v);
    off += u_first || v_first ? 0 : 1;
  }
  return off;
}

// On a simplified layout some patches hold singular vertices, which are no grids: a rectangle
// is mapped by its grid (each quad onto an axis-aligned rectangle) when every rectangle with a
// side in its two classes of sides is a grid (re-derived here: grids by counting quads around vertices, classes
// by joining opposite and glued sides). Returns how many are.
std::size_t expect_grid_maps_where_classes_are_grids(const std::string& name, const Mesh& m, std::size_t max_moves)
{
  Graph simplified = QD::extract_separatrix_graph(m);
  QD::simplify_separatrix_graph(simplified, QD::parameters::max_moves(max_moves));
  QD::Quad_domain ds = QD::make_quad_domain(simplified);
  const double l = mean_edge_length(m);
  QD::size_quad_domain(ds, QD::surface_side_lengths(ds, simplified), 1 / (1.1 * l), 1.1 / l);
  const QD::Quad_domain_parametrization ps = QD::parametrize_over_quad_domain(simplified, ds);
  // A patch is a grid when its quads around each of its vertices are 4 inside, 2 along a side
  // and 1 at exactly four vertices (its corners): no singular vertex inside, no turn on a side.
  std::vector<bool> grid(simplified.number_of_patches(), true);
  std::vector<std::size_t> one_quad(simplified.number_of_patches(), 0);
  for(auto v : m.vertices()) {
    std::map<std::size_t, std::size_t> quads; // per patch around v
    for(auto f : CGAL::faces_around_target(m.halfedge(v), m))
      if(f != Mesh::null_face()) ++quads[simplified.patch_of_face(f)];
    const bool inside = quads.size() == 1 && !CGAL::is_border(v, m);
    for(const auto& [patch, n] : quads) {
      one_quad[patch] += n == 1 ? 1 : 0;
      if(n == 3 || n > 4 || (inside && n != 4)) grid[patch] = false;
    }
  }
  for(std::size_t p = 0; p < grid.size(); ++p) grid[p] = grid[p] && one_quad[p] == 4;
  // The classes of sides, side 4 r + k: opposite sides of a rectangle, and glued sides.
  std::vector<std::size_t> parent(4 * ds.number_of_rectangles());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(std::size_t r = 0; r < ds.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      const QD::Domain_side& s = ds.rectangle(r).glued[k];
      parent[find(4 * r + k)] = find(4 * r + (k + 2) % 4);
      if(s.rectangle != QD::Quad_domain::none) parent[find(4 * r + k)] = find(4 * s.rectangle + s.side);
    }
  std::vector<bool> class_of_grids(parent.size(), true);
  for(std::size_t r = 0; r < ds.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) class_of_grids[find(4 * r + k)] = class_of_grids[find(4 * r + k)] && grid[ds.rectangle(r).patch];
  auto among_grids = [&](std::size_t r) { return class_of_grids[find(4 * r)] && class_of_grids[find(4 * r + 1)]; };
  const std::set<std::size_t> listed(ps.grid_rectangles.begin(), ps.grid_rectangles.end());
  std::size_t expected = 0;
  for(std::size_t r = 0; r < ds.number_of_rectangles(); ++r) {
    expected += among_grids(r) ? 1 : 0;
    EXPECT_EQ(listed.count(r) == 1, among_grids(r)) << "rectangle " << r;
  }
  EXPECT_EQ(quads_off_grid(simplified, ds, ps, listed), 0u);
  std::cout << name << ", simplified (" << max_moves << " moves): " << ds.number_of_rectangles()
            << " rectangles, " << listed.size() << " of them mapped by their grids\n";
  return expected;
}

// A cycle or two on an artist mesh leaves many of its classes of sides (strips of grids)
// untouched: those are mapped by their grids (scorpion: 510 of 880 rectangles after 200 moves).
// On fandisk every class meets a changed patch: none is.
TEST(Parametrization, SimplifiedLayoutsMapByGridsTheClassesOfGrids)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* name : {"scorpion_quad.obj", "snail_quad.obj"}) {
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / ".." / "wild" / name).string(), m).has_errors());
    const std::size_t grids = expect_grid_maps_where_classes_are_grids(name, m, 200);
    EXPECT_GT(grids, 0u);
    EXPECT_LT(grids, QD::make_quad_domain(QD::extract_separatrix_graph(m)).number_of_rectangles());
  }
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / "fandisk_quad.off").string(), m).has_errors());
  expect_grid_maps_where_classes_are_grids("fandisk_quad.off", m, 200);
}

// On the input's own layout every patch is a grid of quads, mapped by its grid: each quad onto
// an axis-aligned rectangle, the columns and rows at the mean arc-length fractions of their
// class's sides. Where every edge has one length (a cube, a flat grid with a hole), sized by the
// numbers of edges along the sides, every vertex lies on an integer point, so the remesh at the
// integer points (no unfolding) is the input itself, vertex for vertex.
TEST(Parametrization, GridPatchesAreMappedByTheirGrid)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  auto map_by_counts = [](const Graph& g, QD::Quad_domain& d) {
    std::vector<double> edges(4 * d.number_of_rectangles());
    for(std::size_t r = 0; r < d.number_of_rectangles(); ++r)
      for(unsigned k = 0; k < 4; ++k) edges[4 * r + k] = double(g.arc(d.rectangle(r).darts[k] / 2).halfedges.size());
    QD::size_quad_domain(d, edges, 1.0, 1.0);
    const QD::Quad_domain_parametrization p = QD::parametrize_over_quad_domain(g, d);
    EXPECT_EQ(p.grid_rectangles.size(), d.number_of_rectangles());
    EXPECT_TRUE(p.fallback_rectangles.empty());
    const std::set<std::size_t> all(p.grid_rectangles.begin(), p.grid_rectangles.end());
    EXPECT_EQ(quads_off_grid(g, d, p, all), 0u);
    const auto counts = laid_folded_and_flat(QD::Interpolation_domains(d), p);
    EXPECT_EQ(counts[0] + counts[1] + counts[2], 0u);
    return p;
  };
  for(const char* name : {"fandisk_quad.off", "drillhole_quad.off"}) {
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / name).string(), m).has_errors());
    const Graph g = QD::extract_separatrix_graph(m);
    QD::Quad_domain d = QD::make_quad_domain(g);
    map_by_counts(g, d);
    // The check sees a map that is no grid map: mean value coordinates, every side by arc length.
    const QD::Quad_domain_parametrization mvc = QD::parametrize_over_quad_domain(g, d, QD::parameters::grid_patches(false));
    std::set<std::size_t> all;
    for(std::size_t r = 0; r < d.number_of_rectangles(); ++r) all.insert(r);
    const std::size_t off = quads_off_grid(g, d, mvc, all);
    EXPECT_GT(off, 0u);
    std::cout << name << ": " << d.number_of_rectangles() << " grids; by mean value coordinates " << off << " of "
              << m.number_of_faces() << " quads are off the grid\n";
  }
  for(int shape = 0; shape < 2; ++shape) {
    SCOPED_TRACE(shape == 0 ? "cube" : "grid with a hole");
    Mesh m;
    if(shape == 0) QD::make_twisted_cube(6, 0, m);
    else QD::make_quad_grid(9, 7, {{4, 3}}, m);
    const Graph g = QD::extract_separatrix_graph(m);
    QD::Quad_domain d = QD::make_quad_domain(g);
    const QD::Quad_domain_parametrization p = map_by_counts(g, d);
    std::size_t off_grid = 0;
    for(const QD::Domain_point& q : p.vertex_points)
      off_grid += std::abs(q.u - std::round(q.u)) > 1e-12 || std::abs(q.v - std::round(q.v)) > 1e-12 ? 1 : 0;
    EXPECT_EQ(off_grid, 0u);
    Mesh out;
    QD::remesh_quad_domain(g, d, p, out, QD::parameters::unfold_quads(false));
    EXPECT_EQ(out.number_of_faces(), m.number_of_faces());
    EXPECT_EQ(out.number_of_vertices(), m.number_of_vertices());
    std::set<std::array<double, 3>> input;
    for(auto v : m.vertices()) input.insert({{m.point(v).x(), m.point(v).y(), m.point(v).z()}});
    std::size_t moved = 0;
    for(auto v : out.vertices()) {
      const auto& x = out.point(v);
      const auto it = input.lower_bound({{x.x() - 1e-9, -HUGE_VAL, -HUGE_VAL}});
      bool found = false;
      for(auto jt = it; jt != input.end() && (*jt)[0] <= x.x() + 1e-9 && !found; ++jt)
        found = std::abs((*jt)[1] - x.y()) <= 1e-9 && std::abs((*jt)[2] - x.z()) <= 1e-9;
      moved += found ? 0 : 1;
    }
    EXPECT_EQ(moved, 0u);
  }
}

// The pipeline on the input's own layout (max_moves 0): the grid map is the input's own
// parametrization, which neither the smoothing nor a second sizing changes: the final sizes are
// those of the arcs' lengths, and every point is the grid map's at them. With grid_patches(false)
// the same layout is mapped by mean value coordinates and smoothed (some vertices change
// rectangle, and the energy falls).
TEST(Parametrization, GridMapOfTheInputLayoutIsNeitherSmoothedNorSizedAgain)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / "fandisk_quad.off").string(), m).has_errors());
  const double l = 0.5 * mean_edge_length(m);
  const auto r = CGAL::simplify_quad_domain(m, QD::parameters::max_moves(0).target_edge_length(l));
  ASSERT_TRUE(r.has_domain) << r.domain_error;
  EXPECT_EQ(r.parametrization.grid_rectangles.size(), r.domain.number_of_rectangles());
  EXPECT_EQ(r.smoothing.energy.size(), 1u); // the energy of the map as it is, no pass
  EXPECT_EQ(r.smoothing.moved_to_other_rectangle, 0u);
  // Sized once, from the surface, by the rectangles' shapes (the default fit).
  EXPECT_TRUE(QD::every_patch_is_a_grid(r.simplified_graph, r.domain));
  EXPECT_EQ(r.sizing.fit, QD::Sizing_fit::shapes);
  QD::Quad_domain d = QD::make_quad_domain(r.simplified_graph);
  const auto interval = QD::scale_interval_for_edge_length(l);
  QD::size_quad_domain(d, QD::surface_side_lengths(d, r.simplified_graph), interval.first, interval.second, 1001,
                       QD::Sizing_fit::shapes);
  std::size_t resized = 0;
  for(std::size_t i = 0; i < d.number_of_rectangles(); ++i) resized += d.rectangle(i).size == r.domain.rectangle(i).size ? 0 : 1;
  EXPECT_EQ(resized, 0u);
  const QD::Quad_domain_parametrization p = QD::parametrize_over_quad_domain(r.simplified_graph, r.domain);
  ASSERT_EQ(p.vertex_points.size(), r.parametrization.vertex_points.size());
  std::size_t moved = 0;
  for(std::size_t v = 0; v < p.vertex_points.size(); ++v) {
    const QD::Domain_point &a = p.vertex_points[v], &b = r.parametrization.vertex_points[v];
    moved += a.rectangle == b.rectangle && a.u == b.u && a.v == b.v ? 0 : 1;
  }
  EXPECT_EQ(moved, 0u);
  const auto smoothed = CGAL::simplify_quad_domain(m, QD::parameters::max_moves(0).target_edge_length(l).grid_patches(false));
  ASSERT_TRUE(smoothed.has_domain);
  EXPECT_TRUE(smoothed.parametrization.grid_rectangles.empty());
  EXPECT_EQ(smoothed.sizing.fit, QD::Sizing_fit::shapes);
  EXPECT_GT(smoothed.smoothing.energy.size(), 1u);
  EXPECT_LT(smoothed.smoothing.energy.back(), smoothed.smoothing.energy.front());
  std::cout << "fandisk's own layout at half the edge length: " << r.domain.number_of_rectangles() << " grids, "
            << r.remesh.number_of_faces() << " quads, angle deviation " << r.remesh_quality.angle_deviation_deg
            << " deg; by mean value coordinates and smoothed, " << smoothed.remesh.number_of_faces() << " quads, "
            << smoothed.remesh_quality.angle_deviation_deg << " deg\n";
}

} // namespace
