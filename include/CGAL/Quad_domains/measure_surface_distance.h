// The distance from one surface to another as Metro measures it: points sampled uniformly at
// random on the faces of the first (quads split along a diagonal), each at its distance to the
// nearest point of the second; their root mean square and their maximum.
#ifndef CGAL_QUAD_DOMAINS_MEASURE_SURFACE_DISTANCE_H
#define CGAL_QUAD_DOMAINS_MEASURE_SURFACE_DISTANCE_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Random.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What `surface_distance()` measures, in the units of the meshes' points.
struct Surface_distance
{
  double rms = 0; ///< root mean square of the samples' distances
  double max = 0; ///< the largest of them
};

/// \ingroup PkgQuadDomainsRef
/// The distance from the surface of `from` to that of `to` (polygon meshes whose faces are
/// split into triangles for the measure): about `samples` points drawn uniformly at random on
/// the faces of `from` (from a generator seeded by `seed`, so that a measure repeats), each at
/// its distance to the nearest point of `to`. Measure both ways for a symmetric figure (Metro's).
template <class PolygonMesh>
Surface_distance surface_distance(const PolygonMesh& from, const PolygonMesh& to, std::size_t samples = 100000, unsigned seed = 0)
{
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  typedef CGAL::Surface_mesh<Point_3> Triangle_mesh;
  Triangle_mesh a, b;
  CGAL::copy_face_graph(from, a);
  CGAL::copy_face_graph(to, b);
  CGAL::Polygon_mesh_processing::triangulate_faces(a);
  CGAL::Polygon_mesh_processing::triangulate_faces(b);
  // Uniform samples: per triangle its share of `samples` by area (the fraction drawn), each at
  // uniform barycentric coordinates, from a generator of our own so that a measure repeats.
  CGAL::Random random(seed);
  std::vector<Point_3> points;
  double total = 0;
  for(auto f : faces(a)) total += std::sqrt(CGAL::to_double(CGAL::squared_area(a.point(a.source(a.halfedge(f))),
                                                                               a.point(a.target(a.halfedge(f))),
                                                                               a.point(a.target(a.next(a.halfedge(f)))))));
  for(auto f : faces(a)) {
    const Point_3 &p = a.point(a.source(a.halfedge(f))), &q = a.point(a.target(a.halfedge(f))), &r = a.point(a.target(a.next(a.halfedge(f))));
    const double share = total > 0 ? double(samples) * std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, r))) / total : 0.0;
    std::size_t n = std::size_t(share);
    if(random.get_double() < share - double(n)) ++n;
    for(std::size_t i = 0; i < n; ++i) {
      double u = random.get_double(), v = random.get_double();
      if(u + v > 1) u = 1 - u, v = 1 - v;
      points.push_back(p + u * (q - p) + v * (r - p));
    }
  }
  typedef CGAL::AABB_face_graph_triangle_primitive<Triangle_mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> Tree;
  Tree tree(faces(b).first, faces(b).second, b);
  tree.accelerate_distance_queries();
  Surface_distance d;
  double sum = 0;
  for(const Point_3& p : points) {
    const double s = CGAL::to_double(tree.squared_distance(p));
    sum += s;
    d.max = (std::max)(d.max, s);
  }
  d.rms = points.empty() ? 0.0 : std::sqrt(sum / double(points.size()));
  d.max = std::sqrt(d.max);
  return d;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
