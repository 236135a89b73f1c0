// Dense 0-based indices of the vertices, halfedges and faces of a mesh, so that per-element
// data of the package lives in plain vectors (fast, and independent of the mesh type); and the
// local rules of quad meshes every stage shares: valence, irregular vertices, straight steps.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_MESH_INDICES_H
#define CGAL_QUAD_DOMAINS_INTERNAL_MESH_INDICES_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <vector>
#include <cstddef>

namespace CGAL {
namespace Quad_domains {
namespace internal {

template <class PolygonMesh>
class Mesh_indices
{
  typedef boost::graph_traits<PolygonMesh> GT;

public:
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename CGAL::GetInitializedVertexIndexMap<PolygonMesh>::const_type Vertex_index_map;
  typedef typename CGAL::GetInitializedHalfedgeIndexMap<PolygonMesh>::const_type Halfedge_index_map;
  typedef typename CGAL::GetInitializedFaceIndexMap<PolygonMesh>::const_type Face_index_map;

  Mesh_indices() = default;
  explicit Mesh_indices(const PolygonMesh& mesh)
    : vim_(CGAL::get_initialized_vertex_index_map(mesh)),
      him_(CGAL::get_initialized_halfedge_index_map(mesh)),
      fim_(CGAL::get_initialized_face_index_map(mesh))
  {
    // Index maps of some meshes (Surface_mesh with removed elements) are not dense: size by the largest.
    for(vertex_descriptor v : vertices(mesh)) nv_ = (std::max)(nv_, std::size_t(get(vim_, v)) + 1);
    for(halfedge_descriptor h : halfedges(mesh)) nh_ = (std::max)(nh_, std::size_t(get(him_, h)) + 1);
    for(face_descriptor f : faces(mesh)) nf_ = (std::max)(nf_, std::size_t(get(fim_, f)) + 1);
  }

  std::size_t operator()(vertex_descriptor v) const { return get(vim_, v); }
  std::size_t operator()(halfedge_descriptor h) const { return get(him_, h); }
  std::size_t operator()(face_descriptor f) const { return get(fim_, f); }

  /// The vertices of `mesh` by index (null where an index is unused).
  std::vector<vertex_descriptor> vertices_by_index(const PolygonMesh& mesh) const
  {
    std::vector<vertex_descriptor> v(nv_);
    for(vertex_descriptor x : vertices(mesh)) v[get(vim_, x)] = x;
    return v;
  }

  std::size_t vertex_bound() const { return nv_; }
  std::size_t halfedge_bound() const { return nh_; }
  std::size_t face_bound() const { return nf_; }

private:
  Vertex_index_map vim_;
  Halfedge_index_map him_;
  Face_index_map fim_;
  std::size_t nv_ = 0, nh_ = 0, nf_ = 0;
};

// Number of edges incident to `v`.
template <class PolygonMesh>
std::size_t valence(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& mesh)
{
  std::size_t n = 0;
  for(auto h : CGAL::halfedges_around_target(v, mesh)) { (void)h; ++n; }
  return n;
}

// Steps of a separatrix at the vertex target(h), faces being counter-clockwise: straight on
// (leaving by the halfedge opposite to h at an interior vertex of valence 4), or turning.
template <class PolygonMesh>
typename boost::graph_traits<PolygonMesh>::halfedge_descriptor
straight_ahead(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& mesh)
{
  return next(opposite(next(h, mesh), mesh), mesh);
}

template <class PolygonMesh>
typename boost::graph_traits<PolygonMesh>::halfedge_descriptor
left_turn(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& mesh)
{
  return next(h, mesh);
}

template <class PolygonMesh>
typename boost::graph_traits<PolygonMesh>::halfedge_descriptor
right_turn(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& mesh)
{
  return opposite(prev(opposite(h, mesh), mesh), mesh);
}

// Sec. 3.8 and DESIGN.md section 2: irregular (singular) vertices are interior vertices of
// valence != 4 and boundary vertices of valence != 3.
template <class PolygonMesh>
bool is_irregular(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& mesh)
{
  const std::size_t n = valence(v, mesh);
  if(n == 0) return false; // isolated vertex: not part of the surface
  return CGAL::is_border(v, mesh) ? n != 3 : n != 4;
}

// The `vertex_point_map` of `np`, or the mesh's own points.
template <class PolygonMesh, class NamedParameters>
auto vertex_point_map(const PolygonMesh& mesh, const NamedParameters& np)
{
  return CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                            get_const_property_map(CGAL::vertex_point, mesh));
}

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
