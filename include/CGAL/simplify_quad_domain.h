// The entry point of the Quad_domains package: the pipeline of Tarini et al. (2011) on a quad
// mesh. Stages available so far: extraction of the separatrix graph (Sec. 3.8) and its
// simplification (Sec. 3.2-3.7).
#ifndef CGAL_SIMPLIFY_QUAD_DOMAIN_H
#define CGAL_SIMPLIFY_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/parameters.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>

#include <chrono>

namespace CGAL {
namespace Quad_domains {

/// Counts and energy of one separatrix graph.
struct Graph_counts
{
  std::size_t separatrices = 0;
  std::size_t crossings = 0;
  std::size_t patches = 0;
  std::size_t rectangular_patches = 0;
  double energy = 0;
  double drift = 0;
};

/// \ingroup PkgQuadDomainsRef
/// Counts and energy (Sec. 3.2) of `graph`; `np` as for `simplify_separatrix_graph()`.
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

/// What `simplify_quad_domain()` returns.
template <class PolygonMesh>
struct Quad_domain_result
{
  Separatrix_graph<PolygonMesh> initial_graph;    ///< the separatrices of the input (Sec. 3.8)
  Separatrix_graph<PolygonMesh> simplified_graph; ///< after simplification (Sec. 3.3-3.7)
  Graph_counts before, after;
  Simplification_statistics simplification;
  double extraction_seconds = 0;
  double simplification_seconds = 0;
};

} // namespace Quad_domains

/// \ingroup PkgQuadDomainsRef
/// Runs the pipeline of the paper on the quad mesh `mesh`: extracts its graph of separatrices
/// and simplifies it. The named parameters are those of
/// `Quad_domains::extract_separatrix_graph()` and `Quad_domains::simplify_separatrix_graph()`
/// (start the chain in `CGAL::Quad_domains::parameters`).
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
  Quad_domains::Quad_domain_result<PolygonMesh> r{std::move(initial), std::move(simplified), {}, {}, stats, 0, 0};
  r.before = Quad_domains::count_graph(r.initial_graph, np);
  r.after = Quad_domains::count_graph(r.simplified_graph, np);
  r.extraction_seconds = std::chrono::duration<double>(t1 - t0).count();
  r.simplification_seconds = std::chrono::duration<double>(t2 - t1).count();
  return r;
}

} // namespace CGAL

#endif
