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
/// Measures the separatrices of `graph` with the energy of Sec. 3.2.
/// The named parameters are those of the energy, as in `simplify_separatrix_graph()`:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{drift_weight}
///     \cgalParamDescription{the weight `k` of the drift in the energy `k * drift + extension` (Sec. 3.2)}
///     \cgalParamType{double}
///     \cgalParamDefault{5 (the paper's value)}
///   \cgalParamNEnd
///   \cgalParamNBegin{field_direction_map}
///     \cgalParamDescription{one direction of the cross field per face\, against which the drift and
///       extension of each edge are measured}
///     \cgalParamType{a face property map of `Vector_3`: a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::face_descriptor` as key type and the `Vector_3` of the
///       kernel of the vertex points as value type}
///     \cgalParamDefault{the field induced by the quad edges}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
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
/// rejected. The singular nodes and the anchors, and their ports, stay as they are, and so does the boundary. An
/// interior separatrix that ends at a regular boundary vertex has one port: moves may end it
/// anywhere else on the boundary, and may end a separatrix between two ports on the boundary at
/// both ends instead; the boundary separatrices are split again at the boundary nodes of the
/// result. `graph` is replaced by the simplified graph.
///
/// The named parameters come from `CGAL::Quad_domains::parameters`:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{drift_weight}
///     \cgalParamDescription{the weight `k` of the drift in the energy `k * drift + extension` (Sec. 3.2)}
///     \cgalParamType{double}
///     \cgalParamDefault{5 (the paper's value)}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_handling}
///     \cgalParamDescription{`Feature_handling::freeze` keeps every separatrix lying on creases
///       (Sec. 3.7); with `none` or `snap` they may be deleted like any other}
///     \cgalParamType{`Feature_handling`}
///     \cgalParamDefault{`Feature_handling::none`}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{the creases\, as given to `extract_separatrix_graph()`; the separatrices
///       of the simplified graph whose every edge is marked are tagged `on_crease`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::edge_descriptor` as key type and `bool` as value type}
///     \cgalParamDefault{no crease: a constant map whose value is `false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{field_direction_map}
///     \cgalParamDescription{one direction of the cross field per face\, against which the drift and
///       extension of each edge are measured (Sec. 3.2)}
///     \cgalParamType{a face property map of `Vector_3`: a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::face_descriptor` as key type and the `Vector_3` of the
///       kernel of the vertex points as value type}
///     \cgalParamDefault{the field induced by the quad edges}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
///   \cgalParamNBegin{moves_per_cycle}
///     \cgalParamDescription{the moves the search of one cycle may perform before it gives up; doubled
///       for the whole run (up to 8 times) while the first scan of openings closes no cycle only
///       because searches ran out of moves (`Simplification_statistics::budget_doublings`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{200}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_class_spread}
///     \cgalParamDescription{the shape guard (beyond the paper, DESIGN.md section 4b): a cycle is
///       refused when, after it, the sides of the patches that the domain's sizing ties into one
///       class (opposite in a patch, or shared by two; Sec. 4.6) run along numbers of input edges
///       more than this ratio apart (`side_edge_counts()`; on the input's own layout they are
///       equal), or than the input graph's largest such spread if that is larger. It only ever
///       prevents cycles: fewer patches are removed, and the remesh's quads are squarer where the
///       paper's search ties a side of many edges to one of few
///       (`Simplification_statistics::spread_rejections`). Each closed cycle then costs a walk over
///       the mesh. Infinity gives the paper's search exactly}
///     \cgalParamType{double}
///     \cgalParamDefault{infinity}
///   \cgalParamNEnd
///   \cgalParamNBegin{slanted_crossings}
///     \cgalParamDescription{whether new separatrices may cross others at a slant (R1'): share an
///       edge that is the transverse step of one and a straight step of the other, whose two
///       passages are the only ones at its ends; one crossing
///       (`Separatrix_graph::number_of_slanted_crossings()`). Without it no separatrix can drift
///       where every edge already belongs to one (fully crossed inputs, as remeshers make them).
///       The domain of rectangles does not take such graphs yet (`make_quad_domain()` throws)}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
///   \cgalParamNBegin{max_moves}
///     \cgalParamDescription{a budget of moves for the whole run; when it runs out the current cycle
///       is undone and the last consistent graph is kept (`Simplification_statistics::budget_exhausted`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{no limit (`std::numeric_limits<std::size_t>::max()`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{time_limit}
///     \cgalParamDescription{a budget of time for the whole run\, in seconds; when it runs out the
///       current cycle is undone and the last consistent graph is kept
///       (`Simplification_statistics::budget_exhausted`)}
///     \cgalParamType{double}
///     \cgalParamDefault{no limit (`std::numeric_limits<double>::infinity()`)}
///   \cgalParamNEnd
///   \cgalParamNBegin{opening_scan}
///     \cgalParamDescription{where the scan of opening moves starts after a successful cycle:
///       `Opening_scan::restart` or `Opening_scan::resume`}
///     \cgalParamType{`Opening_scan`}
///     \cgalParamDefault{`Opening_scan::restart`}
///   \cgalParamNEnd
///   \cgalParamNBegin{configuration_memory}
///     \cgalParamDescription{which configurations a move is compared against (Sec. 3.6):
///       `Configuration_memory::whole_run` or `Configuration_memory::per_cycle`}
///     \cgalParamType{`Configuration_memory`}
///     \cgalParamDefault{`Configuration_memory::whole_run`}
///   \cgalParamNEnd
///   \cgalParamNBegin{retry_unchanged_openings}
///     \cgalParamDescription{`false` skips an opening move that failed before until a successful
///       cycle changes a separatrix where its searches looked; `true` retries every opening in
///       every scan}
///     \cgalParamType{bool}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{candidate_enumeration}
///     \cgalParamDescription{how the moves from an open port are enumerated:
///       `Candidate_enumeration::corridors` (Sec. 3.5) or `Candidate_enumeration::mesh_search`\,
///       the slower reference that finds the same moves}
///     \cgalParamType{`Candidate_enumeration`}
///     \cgalParamDefault{`Candidate_enumeration::corridors`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_threads}
///     \cgalParamDescription{1\, or 2 to run the path searches from the two open ports side by side
///       (any value above 1 acts as 2); the result is the same}
///     \cgalParamType{unsigned int}
///     \cgalParamDefault{2 where the machine has two cores or more
///       (`std::thread::hardware_concurrency() > 1`)\, else 1}
///   \cgalParamNEnd
///   \cgalParamNBegin{cycle_visitor}
///     \cgalParamDescription{called after each successful cycle with the halfedge chains of the
///       separatrices and a `Cycle_report`}
///     \cgalParamType{a callable convertible to
///       `std::function<void(const std::vector<std::vector<halfedge_descriptor>>&\, const Cycle_report&)>`\,
///       with `halfedge_descriptor` that of `PolygonMesh`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{progress}
///     \cgalParamDescription{called after each successful cycle with a `Cycle_report`\, and also after
///       each opening move that led nowhere (then with `Cycle_report::openings_tried` and
///       `Cycle_report::openings` of the current scan)}
///     \cgalParamType{a callable convertible to `std::function<void(const Cycle_report&)>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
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
  settings.max_class_spread = choose_parameter(get_parameter(np, internal_np::max_class_spread), settings.max_class_spread);
  settings.slanted_crossings = choose_parameter(get_parameter(np, internal_np::slanted_crossings), settings.slanted_crossings);
  settings.max_moves = choose_parameter(get_parameter(np, internal_np::max_moves), settings.max_moves);
  settings.time_limit = choose_parameter(get_parameter(np, internal_np::time_limit), settings.time_limit);
  settings.opening_scan = choose_parameter(get_parameter(np, internal_np::opening_scan), settings.opening_scan);
  settings.memory = choose_parameter(get_parameter(np, internal_np::configuration_memory), settings.memory);
  settings.retry_unchanged_openings = choose_parameter(get_parameter(np, internal_np::retry_unchanged_openings), settings.retry_unchanged_openings);
  settings.threads = choose_parameter(get_parameter(np, internal_np::number_of_threads), settings.threads);
  settings.enumeration = choose_parameter(get_parameter(np, internal_np::candidate_enumeration), settings.enumeration);
  settings.cycle_visitor = choose_parameter(get_parameter(np, internal_np::cycle_visitor), settings.cycle_visitor);
  settings.progress = choose_parameter(get_parameter(np, internal_np::progress), settings.progress);
  const Separatrix_energy<PolygonMesh> energy(mesh, graph.indices(), k, np);
  internal::Separatrix_layout<PolygonMesh> layout(mesh, graph.indices(), energy);
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n)
    if(graph.node(n).kind == Node_kind::anchor) layout.add_anchor(graph.node(n).vertex);
  layout.watch_bare_loops();
  // The interior separatrices; crease ones stay as they are when frozen (Sec. 3.7). The
  // boundary ones are traced again at the end, between the boundary nodes of the result.
  Separatrix_measure boundary_before;
  for(const auto& s : graph.separatrices()) {
    if(s.on_boundary)
      boundary_before += energy.measure(s.halfedges);
    else
      layout.add(s.halfedges, features == Feature_handling::freeze && s.on_crease);
  }
  settings.patch_offset = 2 * long(graph.number_of_patches()) - 2 * long(graph.number_of_crossings()) -
                          long(layout.free_end_count());

  internal::Graph_simplifier<PolygonMesh> simplifier(layout, settings);
  Simplification_statistics stats = simplifier.run();
  std::vector<Chain> chains = simplifier.alive_chains();
  // The statistics measure the whole graph, as measure_separatrix_graph() does.
  Separatrix_measure boundary_after;
  for(const Chain& c : chains)
    if(is_border_edge(c.front(), mesh)) boundary_after += energy.measure(c); // interior ones use no boundary edge
  stats.energy_before += boundary_before.energy(k);
  stats.drift_before += boundary_before.drift;
  stats.energy_after += boundary_after.energy(k);
  stats.drift_after += boundary_after.drift;
  graph = Separatrix_graph<PolygonMesh>(mesh, std::move(chains), ecm);
  return stats;
}

} // namespace Quad_domains
} // namespace CGAL

#endif
