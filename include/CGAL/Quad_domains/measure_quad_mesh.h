// The quality of a quad mesh as the paper's Table 1 measures it: the average deviation of the
// quad corners from a right angle and the average ratio of shortest to longest edge per quad;
// with the counts a remesh is checked by (irregular vertices, folded quads).
#ifndef CGAL_QUAD_DOMAINS_MEASURE_QUAD_MESH_H
#define CGAL_QUAD_DOMAINS_MEASURE_QUAD_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

namespace CGAL {
namespace Quad_domains {
namespace internal {

// How far the quad p[0..3] is from folding: the least, over its corners, of the sine of the
// corner's turn against the quad's normal (Newell's). Not positive: folded (a bow tie, a reflex
// corner) or degenerate.
template <class Point>
double quad_corner_turn(const std::array<Point, 4>& p)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Vector_3 Vector;
  Vector normal = NULL_VECTOR;
  for(int i = 0; i < 4; ++i) normal = normal + CGAL::cross_product(p[i] - CGAL::ORIGIN, p[(i + 1) % 4] - CGAL::ORIGIN);
  const double n = std::sqrt(CGAL::to_double(normal.squared_length()));
  double turn = 1;
  for(int i = 0; i < 4; ++i) {
    const Vector a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
    const double lengths = n * std::sqrt(CGAL::to_double(a.squared_length()) * CGAL::to_double(b.squared_length()));
    if(!(lengths > 0)) return 0;
    turn = (std::min)(turn, CGAL::to_double(CGAL::cross_product(a, b) * normal) / lengths);
  }
  return turn;
}

// The cosine between the normals of the two triangles of the quad p[0..3] split along the
// diagonal from p[a] to p[a + 2]; 0 when one of them is degenerate.
template <class Point>
double diagonal_split_cosine(const std::array<Point, 4>& p, int a)
{
  const auto n1 = CGAL::cross_product(p[(a + 1) % 4] - p[a], p[(a + 2) % 4] - p[a]);
  const auto n2 = CGAL::cross_product(p[(a + 2) % 4] - p[a], p[(a + 3) % 4] - p[a]);
  const double lengths = std::sqrt(CGAL::to_double(n1.squared_length()) * CGAL::to_double(n2.squared_length()));
  return lengths > 0 ? CGAL::to_double(n1 * n2) / lengths : 0.0;
}

// Whether the quad p[0..3] is a bow tie in 3D: split along either diagonal, its two triangles'
// normals are more than 90 degrees apart. (A reflex corner folds one split only.)
template <class Point>
bool is_bow_tie(const std::array<Point, 4>& p)
{
  return diagonal_split_cosine(p, 0) < 0 && diagonal_split_cosine(p, 1) < 0;
}

// How far the quad p[0..3] is from folding by either definition: the least of its corner turn
// (quad_corner_turn()) and the cosine of its flatter diagonal split. Not positive: folded, a bow
// tie, or degenerate.
template <class Point>
double quad_fold_margin(const std::array<Point, 4>& p)
{
  return (std::min)(quad_corner_turn(p), (std::max)(diagonal_split_cosine(p, 0), diagonal_split_cosine(p, 1)));
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// The quality of a quad mesh, as `measure_quad_mesh()` finds it (the paper's Table 1).
struct Quad_mesh_quality
{
  std::size_t vertices = 0;           ///< number of vertices
  std::size_t faces = 0;              ///< number of faces, quads or not
  std::size_t irregular_vertices = 0; ///< interior vertices of valence other than 4
  double angle_deviation_deg = 0;     ///< mean over quad corners of |angle - 90 degrees|
  double edge_ratio = 0;              ///< mean over quads of shortest / longest edge
  std::size_t folded_quads = 0;       ///< quads with a corner turned against the quad's normal
  std::size_t bow_ties = 0;           ///< quads whose two diagonal splits both fold (normals more than 90 degrees apart)
};

/// \ingroup PkgQuadDomainsRef
/// Measures the quads of `mesh` (faces with another number of sides are counted, not measured).
/// A quad is folded when the normal of one of its corners (the cross product of its two edges)
/// points against the quad's normal (Newell's), as at a bow tie or a reflex corner; a bow tie
/// when both its diagonal splits fold.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of `mesh`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, mesh)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_mesh_quality measure_quad_mesh(const PolygonMesh& mesh, const NamedParameters& np = CGAL::parameters::default_values())
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Vector_3 Vector;
  Quad_mesh_quality q;
  q.vertices = num_vertices(mesh);
  q.faces = num_faces(mesh);
  for(auto v : vertices(mesh))
    if(!is_border(v, mesh) && halfedge(v, mesh) != boost::graph_traits<PolygonMesh>::null_halfedge() && degree(v, mesh) != 4)
      ++q.irregular_vertices;
  double angles = 0, ratios = 0;
  std::size_t corners = 0, quads = 0;
  for(auto f : faces(mesh)) {
    std::array<Point, 4> p;
    std::size_t n = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, mesh), mesh)) {
      if(n < 4) p[n] = get(vpm, v);
      ++n;
    }
    if(n != 4) continue;
    ++quads;
    double shortest = std::numeric_limits<double>::infinity(), longest = 0;
    for(int i = 0; i < 4; ++i) {
      const Vector a = p[(i + 1) % 4] - p[i], b = p[(i + 3) % 4] - p[i];
      const double la = std::sqrt(CGAL::to_double(a.squared_length())), lb = std::sqrt(CGAL::to_double(b.squared_length()));
      shortest = (std::min)(shortest, la);
      longest = (std::max)(longest, la);
      if(la > 0 && lb > 0) {
        const double c = (std::max)(-1.0, (std::min)(1.0, CGAL::to_double(a * b) / (la * lb)));
        angles += std::abs(std::acos(c) * 180.0 / 3.14159265358979323846 - 90.0);
      } else {
        angles += 90.0;
      }
      ++corners;
    }
    ratios += longest > 0 ? shortest / longest : 0.0;
    q.folded_quads += internal::quad_corner_turn(p) > 0 ? 0 : 1;
    q.bow_ties += internal::is_bow_tie(p) ? 1 : 0;
  }
  q.angle_deviation_deg = corners > 0 ? angles / double(corners) : 0.0;
  q.edge_ratio = quads > 0 ? ratios / double(quads) : 0.0;
  return q;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
