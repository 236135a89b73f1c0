// Tracing separatrices on a quad mesh: straight chains from a port, and the boundary split
// at its nodes. Shared by the extraction (Sec. 3.8) and the simplification, which traces the
// boundary again where its separatrices end.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_TRACE_SEPARATRICES_H
#define CGAL_QUAD_DOMAINS_INTERNAL_TRACE_SEPARATRICES_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

// Walks from the outgoing halfedge `h` straight through regular vertices (leaving by the
// halfedge opposite to the one it came in by) until `stop(vertex)` holds.
template <class PolygonMesh, class Stop, class Step>
std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>
trace_chain(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, const PolygonMesh& mesh,
            const Stop& stop, const Step& step)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> chain{h};
  const std::size_t bound = num_halfedges(mesh);
  while(!stop(target(h, mesh))) {
    h = step(h);
    chain.push_back(h);
    CGAL_assertion_msg(chain.size() <= bound, "a separatrix does not end");
    if(chain.size() > bound) break;
  }
  return chain;
}

// The first border halfedge, in the mesh's order, of each boundary loop without singular
// vertices: its source is the loop's anchor (see extract_separatrix_graph()).
template <class PolygonMesh, class IsSingular>
std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>
boundary_loop_anchors(const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index, const IsSingular& singular)
{
  std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> anchors;
  std::vector<char> seen(index.halfedge_bound(), 0);
  for(auto h : halfedges(mesh)) {
    if(seen[index(h)] || !is_border(h, mesh)) continue;
    bool plain = true;
    for(auto g : CGAL::halfedges_around_face(h, mesh)) {
      seen[index(g)] = 1;
      plain = plain && !singular(source(g, mesh));
    }
    if(plain) anchors.push_back(h);
  }
  return anchors;
}

// Appends to `chains` (the interior separatrices) the boundary separatrices: the runs of
// boundary edges between boundary nodes, which are the boundary vertices marked in `singular`
// and those where a chain ends. A boundary loop without any node gets one at its first vertex.
template <class PolygonMesh, class IsSingular>
void append_boundary_separatrices(const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index,
                                  const IsSingular& singular,
                                  std::vector<std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>>& chains)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  std::vector<char> boundary_node(index.vertex_bound(), 0), used(index.halfedge_bound(), 0);
  for(auto v : vertices(mesh))
    if(singular(v) && is_border(v, mesh)) boundary_node[index(v)] = 1;
  for(const auto& chain : chains)
    for(auto v : {source(chain.front(), mesh), target(chain.back(), mesh)})
      if(is_border(v, mesh)) boundary_node[index(v)] = 1; // a separatrix ends on the boundary
  const auto along_boundary = [&](halfedge_descriptor h) {
    // The next boundary edge: after a border halfedge its successor, else the turn to the border side.
    return is_border(h, mesh) ? next(h, mesh) : right_turn(h, mesh);
  };
  const auto stop = [&](typename GT::vertex_descriptor w) { return boundary_node[index(w)] != 0; };
  auto trace = [&](halfedge_descriptor h) {
    chains.push_back(trace_chain(h, mesh, stop, along_boundary));
    for(halfedge_descriptor g : chains.back()) used[index(g)] = used[index(opposite(g, mesh))] = 1;
  };
  for(auto v : vertices(mesh)) {
    if(!boundary_node[index(v)]) continue;
    for(halfedge_descriptor h : CGAL::halfedges_around_source(v, mesh))
      if(!used[index(h)] && is_border_edge(h, mesh)) trace(h);
  }
  for(halfedge_descriptor h : halfedges(mesh)) {
    if(used[index(h)] || !is_border(h, mesh)) continue;
    boundary_node[index(source(h, mesh))] = 1; // anchor of a loop without nodes
    trace(h);
  }
}

} // namespace internal

} // namespace Quad_domains
} // namespace CGAL

#endif
