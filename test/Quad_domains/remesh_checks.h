// The checks of a remesh that every remesh test shares: every invariant of the pipeline's
// result (Sec. 4), re-derived from the meshes, and the quality and distance figures.
#ifndef QUAD_DOMAINS_TEST_REMESH_CHECKS_H
#define QUAD_DOMAINS_TEST_REMESH_CHECKS_H

#include "graph_checks.h"

#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/internal/Mesh_topology.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <set>
#include <tuple>
#include <vector>

namespace quad_domains_test {

namespace QD = CGAL::Quad_domains;

inline double mean_edge_length(const Mesh& m)
{
  double total = 0;
  for(auto e : m.edges()) total += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return total / double(m.number_of_edges());
}

inline double bbox_diagonal(const Mesh& m)
{
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

inline std::size_t boundary_loops(const Mesh& m)
{
  return QD::internal::compute_mesh_topology(m, QD::internal::Mesh_indices<Mesh>(m)).boundary_loops;
}

// How the boundary loops of `remesh` lie on those of `input`: the largest distance of a
// boundary vertex of `remesh` to the polyline of the input's boundary edges (0 without
// boundary), and whether each remesh loop lies along one input loop (that of the segment
// nearest to each of its vertices), a different one for each.
struct Boundary_match
{
  double farthest = 0;
  bool one_to_one = true;
};

inline Boundary_match match_boundaries(const Mesh& input, const Mesh& remesh)
{
  std::vector<K::Segment_3> polyline;
  std::vector<std::size_t> loop_of_segment;
  std::vector<char> seen(input.number_of_halfedges(), 0);
  std::size_t loops = 0;
  for(auto h : input.halfedges()) {
    if(!input.is_border(h) || seen[std::size_t(h)]) continue;
    for(auto g : CGAL::halfedges_around_face(h, input)) {
      seen[std::size_t(g)] = 1;
      polyline.emplace_back(input.point(input.source(g)), input.point(input.target(g)));
      loop_of_segment.push_back(loops);
    }
    ++loops;
  }
  Boundary_match b;
  std::set<std::size_t> used;
  std::fill(seen.begin(), seen.end(), 0);
  seen.resize(remesh.number_of_halfedges(), 0);
  for(auto h : remesh.halfedges()) {
    if(!remesh.is_border(h) || seen[std::size_t(h)]) continue;
    std::set<std::size_t> along;
    for(auto g : CGAL::halfedges_around_face(h, remesh)) {
      seen[std::size_t(g)] = 1;
      double nearest = std::numeric_limits<double>::infinity();
      std::size_t loop = 0;
      for(std::size_t i = 0; i < polyline.size(); ++i) {
        const double d = CGAL::squared_distance(remesh.point(remesh.target(g)), polyline[i]);
        if(d < nearest) nearest = d, loop = loop_of_segment[i];
      }
      b.farthest = (std::max)(b.farthest, std::sqrt(nearest));
      along.insert(loop);
    }
    b.one_to_one = b.one_to_one && along.size() == 1 && used.insert(*along.begin()).second;
  }
  return b;
}

// Distances from points of the remesh (vertices, edge midpoints, face centres) to the input
// surface, relative to the diagonal of its bounding box: RMS and maximum.
inline std::pair<double, double> distance_to_input(const Mesh& input, const Mesh& remesh)
{
  Mesh tri = input;
  CGAL::Polygon_mesh_processing::triangulate_faces(tri);
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>> Tree;
  Tree tree(faces(tri).first, faces(tri).second, tri);
  const double diagonal = bbox_diagonal(input);
  double sum = 0, worst = 0;
  std::size_t n = 0;
  auto sample = [&](const K::Point_3& p) {
    const double d = std::sqrt(tree.squared_distance(p));
    sum += d * d;
    worst = (std::max)(worst, d);
    ++n;
  };
  for(auto v : remesh.vertices()) sample(remesh.point(v));
  for(auto e : remesh.edges()) sample(CGAL::midpoint(remesh.point(remesh.source(remesh.halfedge(e))), remesh.point(remesh.target(remesh.halfedge(e)))));
  for(auto f : remesh.faces()) {
    K::Vector_3 c = CGAL::NULL_VECTOR;
    for(auto v : CGAL::vertices_around_face(remesh.halfedge(f), remesh)) c = c + (remesh.point(v) - CGAL::ORIGIN) / 4.0;
    sample(CGAL::ORIGIN + c);
  }
  return {std::sqrt(sum / double(n)) / diagonal, worst / diagonal};
}

struct Remesh_check
{
  std::size_t faces = 0;
  QD::Quad_mesh_quality quality, input;
  double rms = 0, max = 0;
};

typedef Mesh::Edge_index edge_descriptor;
typedef Mesh::Property_map<edge_descriptor, bool> Crease_map;

// The pipeline's result on `m` at `edge_factor` times its mean edge length, with `creases`
// (when given) handled as `features` says.
inline QD::Quad_domain_result<Mesh> run_pipeline(const Mesh& m, double edge_factor, std::vector<QD::Domain_point>& points,
                                                 const Crease_map* creases = nullptr,
                                                 QD::Feature_handling features = QD::Feature_handling::snap,
                                                 std::size_t max_moves = std::numeric_limits<std::size_t>::max())
{
  points.assign(m.number_of_vertices(), QD::Domain_point());
  auto point_map = CGAL::make_property_map(points);
  const auto np =
      QD::parameters::target_edge_length(edge_factor * mean_edge_length(m)).vertex_domain_point_map(point_map).max_moves(max_moves);
  if(creases == nullptr) return CGAL::simplify_quad_domain(m, np);
  return CGAL::simplify_quad_domain(m, np.feature_handling(features).edge_is_constrained_map(*creases));
}

// Every invariant of the pipeline's result `r` on `m`, with `points` its vertex_domain_point_map.
inline Remesh_check expect_valid_result(const std::string& name, const Mesh& m, const QD::Quad_domain_result<Mesh>& r,
                                        const std::vector<QD::Domain_point>& points)
{
  SCOPED_TRACE(name);
  Remesh_check c;
  EXPECT_TRUE(r.has_domain) << r.domain_error;
  if(!r.has_domain) return c;
  const Mesh& out = r.remesh;
  EXPECT_TRUE(CGAL::is_valid_polygon_mesh(out));
  EXPECT_EQ(CGAL::is_closed(out), CGAL::is_closed(m));
  EXPECT_TRUE(CGAL::is_quad_mesh(out));
  // Boundaries: as many loops, each of the remesh's on one of the input's polylines.
  EXPECT_EQ(boundary_loops(out), boundary_loops(m));
  const Boundary_match boundary = match_boundaries(m, out);
  EXPECT_LT(boundary.farthest, 1e-6 * bbox_diagonal(m));
  EXPECT_TRUE(boundary.one_to_one);
  std::size_t non_manifold = 0;
  for(auto v : out.vertices()) non_manifold += CGAL::Polygon_mesh_processing::is_non_manifold_vertex(v, out) ? 1 : 0;
  EXPECT_EQ(non_manifold, 0u);
  // One quad per unit square of the domain; V - E + F as on the input.
  std::size_t cells = 0;
  for(std::size_t i = 0; i < r.domain.number_of_rectangles(); ++i)
    cells += r.domain.rectangle(i).size[0] * r.domain.rectangle(i).size[1];
  EXPECT_EQ(out.number_of_faces(), cells);
  EXPECT_EQ(long(out.number_of_vertices()) - long(out.number_of_edges()) + long(out.number_of_faces()),
            long(m.number_of_vertices()) - long(m.number_of_edges()) + long(m.number_of_faces()));
  // Irregular vertices: inside, exactly the corners of valence other than 4, with those
  // valences; on the boundary, the corners where other than 2 rectangles meet, with one edge
  // more than rectangles (a boundary vertex of the remesh is regular with 3 edges).
  std::multiset<std::size_t> corners, irregular, boundary_corners, boundary_irregular;
  for(std::size_t n = 0; n < r.domain.number_of_nodes(); ++n) {
    const std::size_t valence = r.domain.node_valence(n);
    if(r.domain.is_boundary_node(n) && valence != 2) boundary_corners.insert(valence + 1);
    else if(!r.domain.is_boundary_node(n) && valence != 4) corners.insert(valence);
  }
  for(auto v : out.vertices()) {
    const bool border = bool(CGAL::is_border(v, out));
    if(border && out.degree(v) != 3) boundary_irregular.insert(out.degree(v));
    else if(!border && out.degree(v) != 4) irregular.insert(out.degree(v));
  }
  EXPECT_EQ(irregular, corners);
  EXPECT_EQ(boundary_irregular, boundary_corners);
  // The package's own extraction on the remesh: one rectangular patch per rectangle.
  const Graph again = QD::extract_separatrix_graph(out);
  EXPECT_EQ(again.number_of_patches(), r.domain.number_of_rectangles());
  EXPECT_EQ(again.number_of_rectangular_patches(), again.number_of_patches());
  EXPECT_EQ(again.number_of_crossings(), r.simplified_graph.number_of_crossings());
  // Every vertex has a domain point inside its rectangle (the map given as a named parameter).
  std::size_t outside = 0, mismatched = 0;
  for(auto v : m.vertices()) {
    const QD::Domain_point& p = points[std::size_t(v)];
    const auto& size = r.domain.rectangle(p.rectangle).size;
    if(p.u < -1e-9 || p.v < -1e-9 || p.u > double(size[0]) + 1e-9 || p.v > double(size[1]) + 1e-9) ++outside;
    const QD::Domain_point& q = r.parametrization.vertex_points[r.simplified_graph.indices()(v)];
    mismatched += p.rectangle == q.rectangle && p.u == q.u && p.v == q.v ? 0 : 1;
  }
  EXPECT_EQ(outside, 0u);
  EXPECT_EQ(mismatched, 0u);
  // Smoothing (Sec. 4.4): the energy never increases from pass to pass, and no triangle folds
  // in the parameter domain (none does in the initial map).
  const QD::Smoothing_statistics& sm = r.smoothing;
  EXPECT_FALSE(sm.energy.empty());
  for(std::size_t i = 1; i < sm.energy.size(); ++i) EXPECT_LE(sm.energy[i], sm.energy[i - 1]) << "pass " << i;
  EXPECT_EQ(sm.flipped_before, 0u);
  EXPECT_EQ(sm.flipped_after, 0u);
  EXPECT_EQ(sm.unlaid, 0u);
  std::cout << name << ": smoothing " << sm.energy.front() << " -> " << sm.energy.back() << " in " << sm.partition.size()
            << " passes, folded triangles " << sm.flipped_before << " -> " << sm.flipped_after << ", "
            << sm.moved_to_other_rectangle << " vertices moved to another rectangle\n";
  c.faces = out.number_of_faces();
  c.quality = QD::measure_quad_mesh(out);
  c.input = QD::measure_quad_mesh(m);
  std::tie(c.rms, c.max) = distance_to_input(m, out);
  std::cout << name << ": " << r.domain.number_of_rectangles() << " rectangles, remesh " << c.faces << " quads, "
            << c.quality.irregular_vertices << " irregular; angle deviation " << c.quality.angle_deviation_deg
            << " deg (input " << c.input.angle_deviation_deg << "), edge ratio " << c.quality.edge_ratio << " (input "
            << c.input.edge_ratio << "), folded " << c.quality.folded_quads << "; distance RMS " << 100 * c.rms
            << " %, max " << 100 * c.max << " % of the diagonal\n";
  return c;
}

inline Remesh_check expect_valid_remesh(const std::string& name, const Mesh& m, double edge_factor = 1.0,
                                 const Crease_map* creases = nullptr, QD::Feature_handling features = QD::Feature_handling::snap)
{
  std::vector<QD::Domain_point> points;
  const auto r = run_pipeline(m, edge_factor, points, creases, features);
  return expect_valid_result(name, m, r, points);
}

} // namespace quad_domains_test

#endif
