// Connected components, boundary loops and genus of a polygon mesh, from Euler's formula.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_MESH_TOPOLOGY_H
#define CGAL_QUAD_DOMAINS_INTERNAL_MESH_TOPOLOGY_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>

#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

struct Mesh_topology
{
  std::size_t components = 0;     // connected components with at least one face
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;  // V - E + F over the non-isolated part
  long genus = 0;                 // sum over components of (2 - b - chi) / 2
};

template <class PolygonMesh>
Mesh_topology compute_mesh_topology(const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index)
{
  std::vector<std::size_t> parent(index.vertex_bound());
  std::iota(parent.begin(), parent.end(), std::size_t(0));
  auto find = [&parent](std::size_t x) {
    while(parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for(auto e : edges(mesh)) {
    const std::size_t a = find(index(source(e, mesh))), b = find(index(target(e, mesh)));
    if(a != b) parent[a] = b;
  }

  // Per component (keyed by root vertex): V - E + F and boundary loops.
  std::vector<long> chi(index.vertex_bound(), 0), loops(index.vertex_bound(), 0);
  std::vector<char> used(index.vertex_bound(), 0);
  for(auto v : vertices(mesh)) {
    if(halfedge(v, mesh) == boost::graph_traits<PolygonMesh>::null_halfedge()) continue;
    used[find(index(v))] = 1;
    ++chi[find(index(v))];
  }
  for(auto e : edges(mesh)) --chi[find(index(source(e, mesh)))];
  for(auto f : faces(mesh)) ++chi[find(index(target(halfedge(f, mesh), mesh)))];
  std::vector<char> seen(index.halfedge_bound(), 0);
  for(auto h : halfedges(mesh)) {
    if(!is_border(h, mesh) || seen[index(h)]) continue;
    ++loops[find(index(target(h, mesh)))];
    for(auto g : CGAL::halfedges_around_face(h, mesh)) seen[index(g)] = 1;
  }

  Mesh_topology t;
  for(std::size_t r = 0; r < used.size(); ++r) {
    if(!used[r] || find(r) != r) continue;
    ++t.components;
    t.boundary_loops += loops[r];
    t.euler_characteristic += chi[r];
    t.genus += (2 - loops[r] - chi[r]) / 2;
  }
  return t;
}

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
