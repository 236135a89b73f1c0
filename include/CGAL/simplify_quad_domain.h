// The entry point of the Quad_domains package: the pipeline of Tarini et al. (2011) on a quad
// mesh: extraction of the separatrix graph (Sec. 3.8), its simplification (Sec. 3.2-3.7), the
// abstract domain and its sizing (Sec. 4.1, 4.6), the parametrization (Sec. 4.3) and the remesh.
#ifndef CGAL_SIMPLIFY_QUAD_DOMAIN_H
#define CGAL_SIMPLIFY_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/measure_quad_mesh.h>
#include <CGAL/Quad_domains/parameters.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>
#include <CGAL/Quad_domains/remesh_quad_domain.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>
#include <CGAL/Quad_domains/size_quad_domain.h>
#include <CGAL/Quad_domains/smooth_quad_domain_parametrization.h>

#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <string>
#include <utility>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Counts and energy of one separatrix graph.
struct Graph_counts
{
  std::size_t separatrices = 0;        ///< number of separatrices
  std::size_t crossings = 0;           ///< number of crossing nodes (regular vertices where separatrices cross)
  std::size_t patches = 0;             ///< number of patches
  std::size_t rectangular_patches = 0; ///< patches that are topological rectangles (`Patch::is_rectangle()`)
  double energy = 0;                   ///< k * drift + extension over all separatrices (Sec. 3.2), k the `drift_weight` (default 5)
  double drift = 0;                    ///< total drift of the separatrices, in units of the mesh's mean edge length
};

/// \ingroup PkgQuadDomainsRef
/// Counts and energy (Sec. 3.2) of `graph`. The named parameters are those of the energy, as
/// for `simplify_separatrix_graph()`:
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
Graph_counts count_graph(const Separatrix_graph<PolygonMesh>& graph,
                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Separatrix_measure m = measure_separatrix_graph(graph, np);
  Graph_counts c;
  c.separatrices = graph.number_of_separatrices();
  c.crossings = graph.number_of_crossings();
  c.patches = graph.number_of_patches();
  c.rectangular_patches = graph.number_of_rectangular_patches();
  c.drift = m.drift;
  c.energy = m.energy(choose_parameter(get_parameter(np, internal_np::drift_weight), 5.0));
  return c;
}

/// \ingroup PkgQuadDomainsRef
/// What `simplify_quad_domain()` returns.
template <class PolygonMesh>
struct Quad_domain_result
{
  /// The point type of the vertex points of `PolygonMesh`, and of `remesh`.
  typedef typename boost::property_traits<typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::const_type>::value_type Point_3;

  /// Takes the graphs before and after simplification and its statistics; `simplify_quad_domain()` fills in the rest.
  Quad_domain_result(Separatrix_graph<PolygonMesh> initial, Separatrix_graph<PolygonMesh> simplified,
                     const Simplification_statistics& statistics)
    : initial_graph(std::move(initial)), simplified_graph(std::move(simplified)), simplification(statistics)
  {}

  Separatrix_graph<PolygonMesh> initial_graph;    ///< the separatrices of the input (Sec. 3.8)
  Separatrix_graph<PolygonMesh> simplified_graph; ///< after simplification (Sec. 3.3-3.7)
  /// \var before
  /// `count_graph()` of `initial_graph`
  /// \var after
  /// `count_graph()` of `simplified_graph`
  Graph_counts before, after;
  Simplification_statistics simplification; ///< what the simplification did
  double extraction_seconds = 0;            ///< wall-clock time of the extraction of `initial_graph`, in seconds
  double simplification_seconds = 0;        ///< of the simplification (and the extraction of the graph it starts from), in seconds

  /// Whether the later stages ran: they need every patch of the simplified graph to be a
  /// rectangle; otherwise `domain_error` says why not.
  bool has_domain = false;
  std::string domain_error;                    ///< the message of `make_quad_domain()`'s exception; empty if `has_domain`
  Quad_domain domain;                          ///< Sec. 4.1, sized (Sec. 4.6)
  Domain_sizing sizing;                        ///< the final sizing, from the side lengths of the first smoothed parametrization
  Quad_domain_parametrization parametrization; ///< Sec. 4.3, smoothed (Sec. 4.4)
  Smoothing_statistics smoothing;              ///< the smoothing after the final sizing; `flipped_before` and `moved_to_other_rectangle` span both runs
  CGAL::Surface_mesh<Point_3> remesh;          ///< with the face property "f:rectangle"
  Remesh_statistics remeshing;                 ///< what the remesh did besides sampling (unfolding)
  Quad_mesh_quality remesh_quality;            ///< `measure_quad_mesh()` of `remesh`
  Quad_mesh_quality input_quality;             ///< `measure_quad_mesh()` of the input, to judge the remesh against
  double domain_seconds = 0;                   ///< wall-clock time of building the domain and its first sizing, in seconds
  double parametrization_seconds = 0;          ///< of the parametrization, both smoothings and the final sizing, in seconds
  double remesh_seconds = 0;                   ///< of the remesh and its measurement, in seconds
};

namespace internal {

// Sizing interleaved with smoothing (Sec. 4.6): the smoothing, the domain sized again from the
// smoothed map's stretch (every point keeping its place relative to its rectangle), and the
// smoothing again.
template <class PolygonMesh, class NamedParameters>
void smooth_and_size_again(Quad_domain_result<PolygonMesh>& r, const std::pair<double, double>& interval, Sizing_fit fit,
                           const NamedParameters& np)
{
  r.smoothing = smooth_quad_domain_parametrization(r.simplified_graph, r.domain, r.parametrization, np);
  std::vector<std::array<std::size_t, 2>> old_size(r.domain.number_of_rectangles());
  for(std::size_t i = 0; i < old_size.size(); ++i) old_size[i] = r.domain.rectangle(i).size;
  r.sizing = size_quad_domain(
      r.domain, parametrized_side_lengths(r.domain, r.parametrization, r.simplified_graph, np),
      interval.first, interval.second, 1001, fit);
  for(Domain_point& p : r.parametrization.vertex_points) {
    if(p.rectangle == Quad_domain::none) continue;
    // A point on a side (within the domain's tolerance, relative to the rectangle's size)
    // goes exactly onto it first, so that it stays there when the rectangle shrinks.
    const auto& old = old_size[p.rectangle];
    const double eps = Quad_domain::side_tolerance(old);
    auto onto_side = [eps](double x, double size) { return std::abs(x) <= eps ? 0.0 : std::abs(x - size) <= eps ? size : x; };
    p.u = onto_side(p.u, double(old[0])) * double(r.domain.rectangle(p.rectangle).size[0]) / double(old[0]);
    p.v = onto_side(p.v, double(old[1])) * double(r.domain.rectangle(p.rectangle).size[1]) / double(old[1]);
  }
  const Smoothing_statistics first = r.smoothing;
  r.smoothing = smooth_quad_domain_parametrization(r.simplified_graph, r.domain, r.parametrization, np);
  bool afresh = false;
  if(r.smoothing.flipped_after > first.flipped_after) {
    // The rescale scaled two glued rectangles differently and folded a triangle across their
    // side that the smoothing could not open: map afresh at the new sizes (the initial map
    // folds none) and smooth that instead.
    r.parametrization = parametrize_over_quad_domain(r.simplified_graph, r.domain, np);
    r.smoothing = smooth_quad_domain_parametrization(r.simplified_graph, r.domain, r.parametrization, np);
    afresh = true;
  }
  r.smoothing.flipped_before = first.flipped_before;
  if(!afresh) r.smoothing.moved_to_other_rectangle += first.moved_to_other_rectangle; // else counted from the fresh map
}

} // namespace internal

} // namespace Quad_domains

/// \ingroup PkgQuadDomainsRef
/// Runs the pipeline of the paper on the quad mesh `mesh`: extracts its graph of separatrices,
/// simplifies it, builds and sizes the abstract domain, parametrizes the mesh over it and
/// remeshes it. The named parameters are those of `Quad_domains::extract_separatrix_graph()`
/// and `Quad_domains::simplify_separatrix_graph()` (start the chain in
/// `CGAL::Quad_domains::parameters`), and:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{target_edge_length}
///     \cgalParamDescription{the edge length the remesh aims at: the scale interval is
///       `scale_interval_for_edge_length()` of it}
///     \cgalParamType{double}
///     \cgalParamDefault{the mean edge length of `mesh`}
///   \cgalParamNEnd
///   \cgalParamNBegin{scale_interval}
///     \cgalParamDescription{the interval of scales w of the sizing (Sec. 4.6); overrides `target_edge_length`}
///     \cgalParamType{`std::pair<double, double>`}
///   \cgalParamNEnd
///   \cgalParamNBegin{sizing_fit}
///     \cgalParamDescription{how the sizing (Sec. 4.6, `Quad_domains::size_quad_domain()`) fits one length
///       per side class: `Quad_domains::Sizing_fit::lengths` (the paper's: the mean of the class's
///       sides) or `Quad_domains::Sizing_fit::shapes` (each rectangle's aspect, beyond the paper:
///       squarer quads, on the input's own layout and on simplified ones)}
///     \cgalParamType{`Quad_domains::Sizing_fit`}
///     \cgalParamDefault{`Quad_domains::Sizing_fit::shapes`}
///   \cgalParamNEnd
///   \cgalParamNBegin{snapping_distance}
///     \cgalParamDescription{with `feature_handling` `snap` or `freeze` and creases in
///       `edge_is_constrained_map`: how far from a rectangle side, in units of the domain, a
///       crease edge is pulled onto it by the smoothing (Sec. 4.5,
///       `Quad_domains::smooth_quad_domain_parametrization()`)}
///     \cgalParamType{double}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_progress}
///     \cgalParamDescription{called after each pass of the smoothing (Sec. 4.4), which runs twice: before
///       and after the domain is sized again from the map (Sec. 4.6)}
///     \cgalParamType{a callable taking a `const Quad_domains::Smoothing_progress&`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_passes}
///     \cgalParamDescription{the most passes of each run of the smoothing}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_tolerance}
///     \cgalParamDescription{each run of the smoothing stops when three passes in a row lower the energy by
///       less than this fraction of it each, on average}
///     \cgalParamType{double}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_aspect_weight}
///     \cgalParamDescription{the weight in [0\, 1] of a triangle's aspect in the smoothing's energy, beside its
///       angles (`Quad_domains::smooth_quad_domain_parametrization()`): 1 is the paper's conformal
///       energy; lower (0.5, say) lets the map stretch a rectangle along its sides rather than shear it
///       where the integer sizes cannot make its quads square (truer right angles, lower edge ratio)}
///     \cgalParamType{double}
///     \cgalParamDefault{1}
///   \cgalParamNEnd
///   \cgalParamNBegin{grid_patches}
///     \cgalParamDescription{whether patches that are grids of the input's quads (where their classes
///       of sides pass through grids alone) are mapped by their grids (`Quad_domains::parametrize_over_quad_domain()`).
///       When every patch is one, as on the input's own layout, that map is the input's own
///       parametrization, which is neither smoothed nor sized again from (the sizing from the arcs'
///       lengths stands); `false` maps every patch by mean value coordinates, smoothed and sized
///       twice as on any other layout}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{unfold_quads}
///     \cgalParamDescription{whether the remesh moves samples off their integer points to unfold
///       quads (`Quad_domains::remesh_quad_domain()`)}
///     \cgalParamType{bool}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_domain_point_map}
///     \cgalParamDescription{a property map filled with the domain point of each vertex of `mesh`}
///     \cgalParamType{a model of `WritablePropertyMap` with `vertex_descriptor` as key and `Domain_point` as value}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Quad_domains::Quad_domain_result<PolygonMesh> simplify_quad_domain(const PolygonMesh& mesh,
                                                                   const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef std::chrono::steady_clock Clock;
  const auto t0 = Clock::now();
  Quad_domains::Separatrix_graph<PolygonMesh> initial = Quad_domains::extract_separatrix_graph(mesh, np);
  const auto t1 = Clock::now();
  // Extraction takes milliseconds: a second one is the simplest copy of the graph.
  Quad_domains::Separatrix_graph<PolygonMesh> simplified = Quad_domains::extract_separatrix_graph(mesh, np);
  Quad_domains::Simplification_statistics stats = Quad_domains::simplify_separatrix_graph(simplified, np);
  const auto t2 = Clock::now();
  Quad_domains::Quad_domain_result<PolygonMesh> r(std::move(initial), std::move(simplified), stats);
  r.before = Quad_domains::count_graph(r.initial_graph, np);
  r.after = Quad_domains::count_graph(r.simplified_graph, np);
  r.input_quality = Quad_domains::measure_quad_mesh(mesh, np);
  r.extraction_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.simplification_seconds = std::chrono::duration<double>(t2 - t1).count();

  // Sec. 4: only a graph of rectangles has a domain.
  try {
    r.domain = Quad_domains::make_quad_domain(r.simplified_graph);
  } catch(const std::invalid_argument& e) {
    r.domain_error = e.what();
    return r;
  }
  r.has_domain = true;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using CGAL::parameters::is_default_parameter;
  std::pair<double, double> interval;
  if constexpr(!is_default_parameter<NamedParameters, Quad_domains::internal_np::scale_interval_t>::value) {
    interval = get_parameter(np, Quad_domains::internal_np::scale_interval);
  } else {
    double length = choose_parameter(get_parameter(np, Quad_domains::internal_np::target_edge_length), 0.0);
    if(!(length > 0)) {
      const auto vpm = Quad_domains::internal::vertex_point_map(mesh, np);
      double total = 0;
      for(auto e : edges(mesh))
        total += std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(e, mesh)), get(vpm, target(e, mesh)))));
      length = num_edges(mesh) > 0 && total > 0 ? total / double(num_edges(mesh)) : 1.0;
    }
    interval = Quad_domains::scale_interval_for_edge_length(length);
  }
  const Quad_domains::Sizing_fit fit =
      choose_parameter(get_parameter(np, Quad_domains::internal_np::sizing_fit), Quad_domains::Sizing_fit::shapes);
  r.sizing = Quad_domains::size_quad_domain(r.domain, Quad_domains::surface_side_lengths(r.domain, r.simplified_graph, np),
                                            interval.first, interval.second, 1001, fit);
  const auto t3 = Clock::now();
  r.parametrization = Quad_domains::parametrize_over_quad_domain(r.simplified_graph, r.domain, np);
  if(r.parametrization.grid_rectangles.size() == r.domain.number_of_rectangles()) {
    // Every patch mapped by its grid (the input's own layout): this is the input's own
    // parametrization, already smooth where Sec. 4.4 would make it so (no jagged side, no
    // vertex to move to another rectangle), and the conformal smoothing only trades the
    // grids' alignment away (worse right angles on every artist mesh measured); without it
    // no rectangle's content changes, so the sizing from the surface stands (Sec. 4.6).
    const Quad_domains::Named_function_parameters<std::size_t, Quad_domains::internal_np::smoothing_passes_t, NamedParameters>
        statistics_only(0, np); // no pass: the statistics of the map as it is
    r.smoothing = Quad_domains::smooth_quad_domain_parametrization(r.simplified_graph, r.domain, r.parametrization, statistics_only);
  } else {
    Quad_domains::internal::smooth_and_size_again(r, interval, fit, np);
  }
  if constexpr(!is_default_parameter<NamedParameters, Quad_domains::internal_np::vertex_domain_point_t>::value) {
    const auto map = get_parameter(np, Quad_domains::internal_np::vertex_domain_point);
    for(auto v : vertices(mesh)) put(map, v, r.parametrization.vertex_points[r.simplified_graph.indices()(v)]);
  }
  const auto t4 = Clock::now();
  r.remeshing = Quad_domains::remesh_quad_domain(r.simplified_graph, r.domain, r.parametrization, r.remesh, np);
  r.remesh_quality = Quad_domains::measure_quad_mesh(r.remesh);
  const auto t5 = Clock::now();
  r.domain_seconds = std::chrono::duration<double>(t3 - t2).count();
  r.parametrization_seconds = std::chrono::duration<double>(t4 - t3).count();
  r.remesh_seconds = std::chrono::duration<double>(t5 - t4).count();
  return r;
}

} // namespace CGAL

#endif
