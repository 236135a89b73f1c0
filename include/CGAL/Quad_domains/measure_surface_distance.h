// The distance from one surface to another as Metro measures it: points sampled uniformly at
// random on the faces of the first (quads split along a diagonal), each at its distance to the
// nearest point of the second; their root mean square and their maximum.
#ifndef CGAL_QUAD_DOMAINS_MEASURE_SURFACE_DISTANCE_H
#define CGAL_QUAD_DOMAINS_MEASURE_SURFACE_DISTANCE_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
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
/// split into triangles for the measure): `samples` points drawn uniformly at random on the
/// faces of `from` (seeded by `seed`, so that a measure repeats), each at its distance to the
/// nearest point of `to`. Measure both ways for a symmetric figure (Metro's).
template <class PolygonMesh>
Surface_distance surface_distance(const PolygonMesh& from, const PolygonMesh& to, std::size_t samples = 100000, unsigned seed = 0)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  typedef CGAL::Surface_mesh<Point_3> Triangle_mesh;
  Triangle_mesh a, b;
  CGAL::copy_face_graph(from, a);
  CGAL::copy_face_graph(to, b);
  PMP::triangulate_faces(a);
  PMP::triangulate_faces(b);
  std::vector<Point_3> points;
  PMP::sample_triangle_mesh(a, std::back_inserter(points),
                            CGAL::parameters::use_random_uniform_sampling(true)
                                .number_of_points_on_faces(samples)
                                .do_sample_vertices(false)
                                .do_sample_edges(false)
                                .random_seed(seed));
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
