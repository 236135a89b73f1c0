// Tracing the initial separatrices of a quad mesh (Sec. 3.8).
#ifndef CGAL_QUAD_DOMAINS_EXTRACT_SEPARATRIX_GRAPH_H
#define CGAL_QUAD_DOMAINS_EXTRACT_SEPARATRIX_GRAPH_H

#include <CGAL/Quad_domains/Separatrix_graph.h>
#include <CGAL/Quad_domains/internal/trace_separatrices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Traces the separatrices of the quad mesh `mesh` and returns their graph (Sec. 3.8).
///
/// A port is an outgoing halfedge of a singular vertex (an interior vertex of valence != 4 or
/// a boundary vertex of valence != 3). The separatrix of a port goes straight through regular
/// vertices until it reaches a singular vertex or the boundary, where it ends. Boundary edges
/// are separatrices too, split at every boundary node. A closed connected component without
/// singular vertices (a torus of regular vertices) gets an anchor node at its first vertex,
/// whose separatrices go round the grid lines back to it (`Node_kind::anchor`). So does a
/// boundary loop without singular vertices where no separatrix ends, at the source of its first
/// border halfedge: its separatrix runs straight into the mesh, so that the patch along the loop
/// is cut open (the belt of a cube, or a torus cut along a loop, becomes one rectangle).
///
/// \param mesh a quad mesh, checked with `check_quad_mesh()`
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{a property map marking the creases; separatrices whose every edge
///       is marked are tagged `on_crease` (Sec. 3.7)}
///     \cgalParamType{a readable edge property map: a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::edge_descriptor` as key type and `bool` as value type}
///     \cgalParamDefault{no crease: a constant map whose value is `false`
///       (`CGAL::Static_boolean_property_map<edge_descriptor\, false>`)}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Separatrix_graph<PolygonMesh> extract_separatrix_graph(const PolygonMesh& mesh,
                                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<edge_descriptor, false>());

  const internal::Mesh_indices<PolygonMesh> index(mesh);
  std::vector<char> singular(index.vertex_bound(), 0);
  std::vector<char> used(index.halfedge_bound(), 0);
  for(auto v : vertices(mesh)) singular[index(v)] = internal::is_irregular(v, mesh) ? 1 : 0;

  std::vector<std::vector<halfedge_descriptor>> chains;
  auto keep = [&](std::vector<halfedge_descriptor> chain) {
    for(halfedge_descriptor h : chain) used[index(h)] = used[index(opposite(h, mesh))] = 1;
    chains.push_back(std::move(chain));
  };

  // A closed component without singular vertices (a torus) would be one patch that is no
  // disk: its first vertex becomes a node, its anchor, whose four ports go round the component
  // along the grid lines and come back to it, cutting it open into one rectangle.
  {
    std::vector<char> seen(index.vertex_bound(), 0);
    for(auto v : vertices(mesh)) {
      if(seen[index(v)] || halfedge(v, mesh) == GT::null_halfedge()) continue; // an isolated vertex: no component
      std::vector<typename GT::vertex_descriptor> stack{v};
      seen[index(v)] = 1;
      bool plain = true;
      while(!stack.empty()) {
        const auto w = stack.back();
        stack.pop_back();
        plain = plain && !singular[index(w)] && !is_border(w, mesh);
        for(halfedge_descriptor h : CGAL::halfedges_around_source(w, mesh))
          if(!seen[index(target(h, mesh))]) {
            seen[index(target(h, mesh))] = 1;
            stack.push_back(target(h, mesh));
          }
      }
      if(plain) singular[index(v)] = 1;
    }
  }

  // Interior separatrices, from every port that does not run along the boundary.
  const auto interior_stop = [&](typename GT::vertex_descriptor w) {
    return singular[index(w)] || bool(is_border(w, mesh));
  };
  const auto straight = [&](halfedge_descriptor h) { return internal::straight_ahead(h, mesh); };
  for(auto v : vertices(mesh)) {
    if(!singular[index(v)]) continue;
    for(halfedge_descriptor h : CGAL::halfedges_around_source(v, mesh)) {
      if(used[index(h)] || is_border_edge(h, mesh)) continue;
      keep(internal::trace_chain(h, mesh, interior_stop, straight));
    }
  }

  // A boundary loop without singular vertices and without any separatrix ending on it gets a
  // node, its anchor, whose separatrix runs straight into the mesh: else the patch along the
  // loop would be no disk (an annulus, as the belt of a cube).
  std::vector<char> end(index.vertex_bound(), 0);
  for(const auto& chain : chains) end[index(source(chain.front(), mesh))] = end[index(target(chain.back(), mesh))] = 1;
  for(halfedge_descriptor loop : internal::boundary_loop_anchors(mesh, index, [&](typename GT::vertex_descriptor v) { return singular[index(v)] != 0; })) {
    bool reached = false;
    for(halfedge_descriptor g : CGAL::halfedges_around_face(loop, mesh)) reached = reached || end[index(source(g, mesh))];
    if(reached) continue;
    const auto a = source(loop, mesh);
    singular[index(a)] = 1;
    for(halfedge_descriptor h : CGAL::halfedges_around_source(a, mesh)) {
      if(is_border_edge(h, mesh)) continue;
      keep(internal::trace_chain(h, mesh, interior_stop, straight));
      end[index(target(chains.back().back(), mesh))] = 1;
    }
  }

  internal::append_boundary_separatrices(mesh, index, [&](typename GT::vertex_descriptor v) { return singular[index(v)] != 0; }, chains);
  return Separatrix_graph<PolygonMesh>(mesh, std::move(chains), ecm);
}

} // namespace Quad_domains
} // namespace CGAL

#endif
