// The public entry point of the graph simplification (Sec. 3).
#ifndef CGAL_QUAD_DOMAINS_SIMPLIFY_SEPARATRIX_GRAPH_H
#define CGAL_QUAD_DOMAINS_SIMPLIFY_SEPARATRIX_GRAPH_H

#include <CGAL/Quad_domains/Graph_simplifier.h>
#include <CGAL/Quad_domains/Separatrix_energy.h>
#include <CGAL/Quad_domains/Separatrix_graph.h>
#include <CGAL/Quad_domains/parameters.h>

#include <CGAL/property_map.h>

#include <limits>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Measures the separatrices of `graph` with the energy of Sec. 3.2 (`drift_weight`,
/// `field_direction_map` and `vertex_point_map` as in `simplify_separatrix_graph()`).
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Separatrix_measure measure_separatrix_graph(const Separatrix_graph<PolygonMesh>& graph,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double k = choose_parameter(get_parameter(np, internal_np::drift_weight), 5.0);
  const Separatrix_energy<PolygonMesh> energy(graph.mesh(), graph.indices(), k, np);
  Separatrix_measure m;
  for(const auto& s : graph.separatrices()) m += energy.measure(s.halfedges);
  return m;
}

/// \ingroup PkgQuadDomainsRef
/// Simplifies the graph of separatrices `graph` by cycles of moves (Sec. 3.3-3.6): each cycle
/// deletes a separatrix, reconnects open ports along new staircase separatrices that obey R1-R4,
/// and closes, lowering the energy `k * drift + extension`; the search is depth first with
/// rollback, and configurations (pairings of ports) seen before with lower or equal energy are
/// rejected. The singular nodes and their ports stay as they are, and so do the separatrices
/// along the boundary. `graph` is replaced by the simplified graph.
///
/// \param np optional named parameters (from `CGAL::Quad_domains::parameters`) among:
///   - `drift_weight`: `k`, default 5 (the paper's value)
///   - `feature_handling`: `Feature_handling::freeze` keeps every separatrix lying on creases
///     (Sec. 3.7); default `none`
///   - `edge_is_constrained_map`: the creases, as given to `extract_separatrix_graph()`
///   - `field_direction_map`: a face property map of `Vector_3`, one direction of the cross
///     field per face; default: the field induced by the quad edges
///   - `vertex_point_map`: default the mesh's points
///   - `moves_per_cycle`: moves the search of one cycle may perform before it gives up, default 200
///   - `max_moves`, `time_limit` (seconds): budgets for the whole run; when one runs out the
///     current cycle is undone and the last consistent graph is kept (`budget_exhausted`)
///   - `opening_scan`: `Opening_scan::restart` (default) or `resume`
///   - `configuration_memory`: `Configuration_memory::whole_run` (default) or `per_cycle`
///   - `retry_unchanged_openings`: `false` (default) skips an opening move that failed before
///     until a successful cycle changes a separatrix where its searches looked; `true` retries
///     every opening in every scan
///   - `candidate_enumeration`: `Candidate_enumeration::corridors` (default, Sec. 3.5) or
///     `mesh_search`, the slower reference that finds the same moves
///   - `number_of_threads`: 1, or 2 (default where the machine has two cores or more) to run
///     the path searches from the two open ports side by side; the result is the same
///   - `cycle_visitor`: called after each successful cycle with the halfedge chains of the
///     separatrices and a `Cycle_report`
///   - `progress`: called after each successful cycle with a `Cycle_report`
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Simplification_statistics simplify_separatrix_graph(Separatrix_graph<PolygonMesh>& graph,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename boost::graph_traits<PolygonMesh>::edge_descriptor edge_descriptor;
  typedef typename internal::Graph_simplifier<PolygonMesh>::Settings Settings;
  typedef std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor> Chain;

  const PolygonMesh& mesh = graph.mesh();
  const double k = choose_parameter(get_parameter(np, internal_np::drift_weight), 5.0);
  const Feature_handling features = choose_parameter(get_parameter(np, internal_np::feature_handling), Feature_handling::none);
  const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    CGAL::Static_boolean_property_map<edge_descriptor, false>());

  Settings settings;
  settings.moves_per_cycle = choose_parameter(get_parameter(np, internal_np::moves_per_cycle), settings.moves_per_cycle);
  settings.max_moves = choose_parameter(get_parameter(np, internal_np::max_moves), settings.max_moves);
  settings.time_limit = choose_parameter(get_parameter(np, internal_np::time_limit), settings.time_limit);
  settings.opening_scan = choose_parameter(get_parameter(np, internal_np::opening_scan), settings.opening_scan);
  settings.memory = choose_parameter(get_parameter(np, internal_np::configuration_memory), settings.memory);
  settings.retry_unchanged_openings = choose_parameter(get_parameter(np, internal_np::retry_unchanged_openings), settings.retry_unchanged_openings);
  settings.threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), settings.threads);
  settings.enumeration = choose_parameter(get_parameter(np, internal_np::candidate_enumeration), settings.enumeration);
  settings.cycle_visitor = choose_parameter(get_parameter(np, internal_np::cycle_visitor), settings.cycle_visitor);
  settings.progress = choose_parameter(get_parameter(np, internal_np::progress), settings.progress);
  settings.patches_minus_crossings = long(graph.number_of_patches()) - long(graph.number_of_crossings());

  const Separatrix_energy<PolygonMesh> energy(mesh, graph.indices(), k, np);
  internal::Separatrix_layout<PolygonMesh> layout(mesh, graph.indices(), energy);
  // Boundary separatrices stay as they are; crease ones too when frozen (Sec. 3.7).
  for(const auto& s : graph.separatrices())
    layout.add(s.halfedges, s.on_boundary || (features == Feature_handling::freeze && s.on_crease));

  internal::Graph_simplifier<PolygonMesh> simplifier(layout, settings);
  const Simplification_statistics stats = simplifier.run();
  std::vector<Chain> chains = simplifier.alive_chains();
  graph = Separatrix_graph<PolygonMesh>(mesh, std::move(chains), ecm);
  return stats;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
