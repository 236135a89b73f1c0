// Writing the separatrices of a graph as OBJ polylines over the mesh's own vertices.
#ifndef CGAL_QUAD_DOMAINS_WRITE_SEPARATRICES_OBJ_H
#define CGAL_QUAD_DOMAINS_WRITE_SEPARATRICES_OBJ_H

#include <CGAL/Quad_domains/Separatrix_graph.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <charconv>
#include <ostream>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Writes one `v` line per mesh vertex, in vertex index order (for a mesh read with
/// `read_quad_mesh()`, the order of the input file), then one `l` line per separatrix listing
/// its vertices (1-based) from its first port to its other end.
///
/// Coordinates are written in the shortest form that reads back to the same `double`, so a
/// file written with fewer digits gets its own numbers back.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`\, the coordinates written}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \returns `os.good()` after writing
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
bool write_separatrices_OBJ(std::ostream& os, const Separatrix_graph<PolygonMesh>& graph,
                            const NamedParameters& np = CGAL::parameters::default_values())
{
  const PolygonMesh& mesh = graph.mesh();
  const auto vpm = internal::vertex_point_map(mesh, np);

  // Vertices in index order, numbered without the gaps an index map may have.
  const auto& index = graph.indices();
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> by_index(index.vertex_bound());
  std::vector<char> present(index.vertex_bound(), 0);
  for(auto v : vertices(mesh)) {
    by_index[index(v)] = v;
    present[index(v)] = 1;
  }
  std::vector<std::size_t> number(index.vertex_bound(), 0);
  for(std::size_t i = 0, next = 1; i < by_index.size(); ++i) {
    if(!present[i]) continue;
    number[i] = next++;
    const auto& p = get(vpm, by_index[i]);
    os << 'v';
    for(double c : {double(p.x()), double(p.y()), double(p.z())}) {
      char buf[32];
      const auto r = std::to_chars(buf, buf + sizeof buf, c);
      os << ' ' << std::string_view(buf, std::size_t(r.ptr - buf));
    }
    os << '\n';
  }
  for(const auto& s : graph.separatrices()) {
    os << 'l' << ' ' << number[index(source(s.halfedges.front(), mesh))];
    for(auto h : s.halfedges) os << ' ' << number[index(target(h, mesh))];
    os << '\n';
  }
  return os.good();
}

} // namespace Quad_domains
} // namespace CGAL

#endif
