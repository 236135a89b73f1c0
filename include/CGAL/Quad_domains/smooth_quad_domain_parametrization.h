// Global smoothing of the parametrization over the domain (Sec. 4.4), in passes. Each pass
// partitions the domain into interpolation domains (Vertex domains first, then Edge, then Face
// for the rectangles left; those whose node or side lay on a domain's boundary for the most
// passes in a row first). A vertex with an edge of M into another domain stays; the others
// move inside their domain's chart and are mapped back, maybe into another rectangle. The
// energy is the conformal energy of Hormann and Greiner (MIPS), the one the paper smooths
// with; a move goes first towards the minimum of the Dirichlet energy (one sparse solve per
// domain), then vertex by vertex down the conformal energy. Every move is shortened until it
// folds no triangle and lowers the energy of the triangles laid in their interpolation
// domains, so the total never increases. Vertices on the mesh's boundary stay where the initial
// parametrization put them, on their unglued side at its arc length, and no move may take a
// vertex beyond an unglued side (there is nothing across).
#ifndef CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H
#define CGAL_QUAD_DOMAINS_SMOOTH_QUAD_DOMAIN_PARAMETRIZATION_H

#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/internal/Mesh_indices.h>
#include <CGAL/Quad_domains/parameters.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>

#include <CGAL/Named_function_parameters.h>

#include <array>
#include <cstddef>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What the smoothing did.
struct Smoothing_statistics
{
  /// The smoothing energy (see `smoothing_aspect_weight` of `smooth_quad_domain_parametrization()`)
  /// before the first pass and after each pass.
  std::vector<double> energy;
  /// Per pass, how many Vertex, Edge and Face domains its partition had.
  std::vector<std::array<std::size_t, 3>> partition;
  std::vector<std::size_t> free_vertices; ///< per pass, the vertices free to move
  std::size_t flipped_before = 0;         ///< triangles folded (clockwise by more than rounding) in the initial parametrization
  std::size_t flipped_after = 0;          ///< and after smoothing
  std::size_t unlaid = 0;                 ///< triangles whose corners share no interpolation domain (after smoothing)
  std::size_t moved_to_other_rectangle = 0; ///< vertices that ended in another rectangle
  std::size_t snapped_edges = 0;    ///< crease edges matched to a side of the domain (Sec. 4.5)
  std::size_t snapped_vertices = 0; ///< their vertices, pulled onto the sides' lines
  /// After smoothing, the largest distance (in units of the domain) of a snapped vertex to its side.
  double snap_residual = 0;
};

/// \ingroup PkgQuadDomainsRef
/// The `smoothing_aspect_weight` of `smooth_quad_domain_parametrization()` by default: 1, the
/// paper's conformal energy. Lower weights give the remesh truer right angles on strained layouts
/// and somewhat lower edge ratios (see the manual's measurements: 0.5 misses the fewest of the
/// corpus's quality bounds), but they also change where the remesh's fragile quads fold, and they
/// stay an option until no quad folds at any of them.
constexpr double default_smoothing_aspect_weight = 1;

/// \ingroup PkgQuadDomainsRef
/// What `smooth_quad_domain_parametrization()` tells its `smoothing_progress` after each pass.
struct Smoothing_progress
{
  std::size_t pass = 0;   ///< the pass just done, from 1
  std::size_t passes = 0; ///< at most this many
  double energy = 0;      ///< the energy after it
  double seconds = 0;     ///< since the smoothing started
};

} // namespace Quad_domains
} // namespace CGAL

#include <CGAL/Quad_domains/internal/Parametrization_smoother.h> // after what it reports

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// Smooths `parametrization` (from `parametrize_over_quad_domain()` on the same graph and
/// domain) in `smoothing_passes` passes at most, stopping earlier when three passes in a row
/// lower the energy by less than `smoothing_tolerance` times it each, on average. Updates its
/// vertex points.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
///   \cgalParamNBegin{feature_handling}
///     \cgalParamDescription{feature snapping (Sec. 4.5) is on with `Feature_handling::snap` or
///       `Feature_handling::freeze`\, with the creases in `edge_is_constrained_map`: every crease
///       edge within `snapping_distance` of a side and along it is pulled onto the side's line;
///       the energy then counts their squared distances too}
///     \cgalParamType{`Feature_handling`}
///     \cgalParamDefault{`Feature_handling::none` (no snapping)}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{the creases\, for feature snapping (see `feature_handling`)}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::edge_descriptor` as key type and `bool` as value type}
///     \cgalParamDefault{no crease: a constant map whose value is `false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{snapping_distance}
///     \cgalParamDescription{how far from a side\, in units of the domain\, a crease edge along it is
///       pulled onto the side's line (see `feature_handling`)}
///     \cgalParamType{double}
///     \cgalParamDefault{1 (one unit of the domain)}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_aspect_weight}
///     \cgalParamDescription{the energy that the smoothing lowers is\, per triangle\, its area times
///       (1 / sin theta) ((r + 1/r) / 2)^w for w this weight\, theta the angle between the images on the
///       surface of its rectangle's two directions and r the ratio of their lengths. At 1 it is the
///       conformal energy (MIPS) of the paper's reading\, which prices a quad stretched along its sides
///       as much as a sheared one; below (0.5 is a good choice on strained layouts)\, stretching costs less\, so that where the integer sizes
///       cannot make every quad square (side classes of unequal lengths) the map stretches the
///       rectangles rather than shear them: truer right angles in the remesh\, at some cost in its
///       edge ratio. At 0 only the angles count. Throws `std::invalid_argument` outside [0\, 1]}
///     \cgalParamType{double}
///     \cgalParamDefault{`default_smoothing_aspect_weight` (1)}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_passes}
///     \cgalParamDescription{the most passes}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{50}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_tolerance}
///     \cgalParamDescription{the smoothing stops when three passes in a row lower the energy by less than
///       this fraction of it each, on average}
///     \cgalParamType{double}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{smoothing_progress}
///     \cgalParamDescription{called after each pass}
///     \cgalParamType{a callable taking a `const Smoothing_progress&`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
Smoothing_statistics smooth_quad_domain_parametrization(const Separatrix_graph<PolygonMesh>& graph, const Quad_domain& domain,
                                                        Quad_domain_parametrization& parametrization,
                                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef decltype(internal::vertex_point_map(graph.mesh(), np)) VertexPointMap;
  typedef internal::Parametrization_smoother<PolygonMesh, VertexPointMap> Smoother;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double aspect_weight =
      choose_parameter(get_parameter(np, internal_np::smoothing_aspect_weight), default_smoothing_aspect_weight);
  if(!(aspect_weight >= 0 && aspect_weight <= 1))
    throw std::invalid_argument("smoothing_aspect_weight must be in [0, 1]");
  Smoother smoother(graph, domain, parametrization, internal::vertex_point_map(graph.mesh(), np), aspect_weight);
  return smoother.smooth(np);
}

} // namespace Quad_domains
} // namespace CGAL

#endif
