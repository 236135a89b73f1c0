// Integer sizes of the domain's rectangles (Sec. 4.6): one length per class of sides that must
// be equal, by least squares against measured lengths, then scaled by w and rounded to integers
// of at least 1, w chosen in an interval to make the rounding error least.
#ifndef CGAL_QUAD_DOMAINS_SIZE_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_SIZE_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>
#include <CGAL/Quad_domains/parameters.h>

#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// \ingroup PkgQuadDomainsRef
/// What sizing chose (Sec. 4.6).
struct Domain_sizing
{
  double scale = 0;                 ///< w: integer size = round(w * length)
  double rounding_error = 0;        ///< mean over sides of ((size - w * length) / (w * length))^2
  std::vector<double> class_lengths; ///< least-squares length of each side class
  std::vector<std::size_t> class_sizes; ///< the integer size of each side class
  /// Per side class, its longest side's length over its shortest's (sides of length 0, not
  /// measured, left out): how far the layout ties together lengths that differ on the surface,
  /// which no sizing can satisfy.
  std::vector<double> class_spreads;
  double largest_class_spread = 1; ///< the largest of them
};

/// \ingroup PkgQuadDomainsRef
/// Sizes of the side classes of `domain` from a measured length per rectangle side
/// (`side_lengths[4 * rectangle + side]`): each class gets the least-squares fit, the mean of
/// its sides; the sizes are round(w * length), at least 1, with w among `samples` evenly
/// spaced values of [w_min, w_max] giving the least mean squared relative rounding error (the
/// smallest such w on ties). Sets the sizes of `domain`.
inline Domain_sizing size_quad_domain(Quad_domain& domain, const std::vector<double>& side_lengths, double w_min,
                                      double w_max, std::size_t samples = 1001)
{
  if(!(w_min > 0) || !(w_max >= w_min) || !std::isfinite(w_max))
    throw std::invalid_argument("the interval of scales must satisfy 0 < w_min <= w_max < infinity");
  CGAL_precondition(side_lengths.size() == 4 * domain.number_of_rectangles());
  const std::size_t n = domain.number_of_side_classes();
  Domain_sizing s;
  s.class_lengths.assign(n, 0);
  std::vector<double> members(n, 0), shortest(n, std::numeric_limits<double>::infinity()), longest(n, 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      const std::size_t c = domain.side_class({r, k});
      const double length = side_lengths[4 * r + k];
      s.class_lengths[c] += length;
      members[c] += 1;
      if(length > 0) shortest[c] = (std::min)(shortest[c], length);
      longest[c] = (std::max)(longest[c], length);
    }
  s.class_spreads.assign(n, 1);
  for(std::size_t c = 0; c < n; ++c) {
    s.class_lengths[c] /= members[c];
    s.class_spreads[c] = longest[c] > 0 ? longest[c] / shortest[c] : 1.0;
    s.largest_class_spread = (std::max)(s.largest_class_spread, s.class_spreads[c]);
  }

  auto size_at = [&](double w, std::size_t c) {
    return (std::max)(std::size_t(1), std::size_t(std::llround(w * s.class_lengths[c])));
  };
  auto error_at = [&](double w) {
    double e = 0, sides = 0;
    for(std::size_t c = 0; c < n; ++c) {
      const double exact = w * s.class_lengths[c];
      if(!(exact > 0)) continue; // a side of zero length: any size is as wrong
      const double rel = (double(size_at(w, c)) - exact) / exact;
      e += members[c] * rel * rel;
      sides += members[c];
    }
    return sides > 0 ? e / sides : 0.0;
  };
  s.scale = w_min;
  s.rounding_error = std::numeric_limits<double>::infinity();
  const std::size_t steps = (std::max)(std::size_t(1), samples - 1);
  for(std::size_t i = 0; i <= steps; ++i) {
    const double w = w_min + (w_max - w_min) * double(i) / double(steps);
    const double e = error_at(w);
    if(e < s.rounding_error) {
      s.rounding_error = e;
      s.scale = w;
    }
  }
  s.class_sizes.resize(n);
  for(std::size_t c = 0; c < n; ++c) s.class_sizes[c] = size_at(s.scale, c);
  domain.set_sizes(s.class_sizes);
  return s;
}

/// \ingroup PkgQuadDomainsRef
/// The length of each rectangle side of `domain` on the surface: the length of its arc in the
/// mesh of `graph` (`side_lengths[4 * rectangle + side]`).
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`\, with which the arcs are measured}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<double> surface_side_lengths(const Quad_domain& domain, const Separatrix_graph<PolygonMesh>& graph,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  const PolygonMesh& mesh = graph.mesh();
  const auto vpm = internal::vertex_point_map(mesh, np);
  std::vector<double> lengths(4 * domain.number_of_rectangles(), 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k)
      for(auto h : graph.arc(domain.rectangle(r).darts[k] / 2).halfedges)
        lengths[4 * r + k] +=
            std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, mesh)), get(vpm, target(h, mesh)))));
  return lengths;
}

/// \ingroup PkgQuadDomainsRef
/// The length of each rectangle side of `domain` on the surface as `parametrization` maps it
/// (`side_lengths[4 * rectangle + side]`): the rectangle's size along the side times the mean
/// stretch along that direction of the triangles mapped into the rectangle alone (weighted by their area
/// in the domain): those laid in its Face domain. When there are none (a rectangle one unit wide
/// whose triangles all reach across it and are laid in Edge domains), its sides get length 0,
/// which counts in their classes' means; on a mesh with boundaries (`Quad_domain::has_boundary()`: an unglued
/// side), where such strips along the boundary are common, those triangles that its Face domain
/// holds measure it instead. (Closed meshes keep the former rule, and so their sizes.) Sizing again from these (Sec. 4.6) follows the parametrization as the
/// smoothing moved it, instead of the separatrices' staircases on the mesh.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the points of the vertices of the mesh of `graph`\, with which the stretch is measured}
///     \cgalParamType{a model of `ReadablePropertyMap` with
///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, graph.mesh())`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <class PolygonMesh, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<double> parametrized_side_lengths(const Quad_domain& domain, const Quad_domain_parametrization& parametrization,
                                              const Separatrix_graph<PolygonMesh>& graph,
                                              const NamedParameters& np = CGAL::parameters::default_values())
{
  const PolygonMesh& mesh = graph.mesh();
  const auto vpm = internal::vertex_point_map(mesh, np);
  const auto by_index = graph.indices().vertices_by_index(mesh);
  std::vector<double> lengths(4 * domain.number_of_rectangles(), 0);
  // Only the triangles mapped into a single rectangle count (Sec. 4.6).
  const Interpolation_domains domains(domain);
  std::vector<double> area(domain.number_of_rectangles(), 0);
  std::vector<std::array<double, 2>> stretch(domain.number_of_rectangles(), {{0, 0}});
  auto add = [&](std::size_t r, const Laid_triangle& l, const Parametrized_triangle& t) {
    const auto& a = l.uv[0];
    const auto& b = l.uv[1];
    const auto& c = l.uv[2];
    const double e[2][2] = {{b[0] - a[0], c[0] - a[0]}, {b[1] - a[1], c[1] - a[1]}};
    const double det = e[0][0] * e[1][1] - e[0][1] * e[1][0];
    if(!(det > 0)) return;
    const auto p0 = get(vpm, by_index[t.vertices[0]]);
    const auto d1 = get(vpm, by_index[t.vertices[1]]) - p0, d2 = get(vpm, by_index[t.vertices[2]]) - p0;
    // J = [d1 d2] E^-1; its columns are the surface's images of the unit steps along u and v.
    const double inv[2][2] = {{e[1][1] / det, -e[0][1] / det}, {-e[1][0] / det, e[0][0] / det}};
    for(int axis = 0; axis < 2; ++axis) {
      const auto column = inv[0][axis] * d1 + inv[1][axis] * d2;
      stretch[r][std::size_t(axis)] += 0.5 * det * std::sqrt(CGAL::to_double(column.squared_length()));
    }
    area[r] += 0.5 * det;
  };
  const auto& points = parametrization.vertex_points;
  auto corners_of = [&](const Parametrized_triangle& t) {
    return std::array<Domain_point, 3>{{points[t.vertices[0]], points[t.vertices[1]], points[t.vertices[2]]}};
  };
  std::vector<Laid_triangle> laid;
  laid.reserve(parametrization.triangles.size());
  for(const Parametrized_triangle& t : parametrization.triangles) {
    laid.push_back(domains.lay(corners_of(t)));
    const Laid_triangle& l = laid.back();
    if(l.domain == Laid_triangle::none || domains[l.domain].kind() != Interpolation_domain::face) continue;
    add(domains[l.domain].piece(0).rectangle, l, t);
  }
  // On a mesh with boundaries, a rectangle none of whose triangles was laid in its Face domain
  // (one unit wide, say, each triangle across it from side to side and laid in an Edge domain):
  // its triangles that its Face domain holds. Not on closed meshes, whose sizes stay as they were.
  const bool open = domain.has_boundary();
  std::vector<char> unmeasured(domain.number_of_rectangles(), 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) unmeasured[r] = open && !(area[r] > 0) ? 1 : 0;
  for(std::size_t i = 0; i < laid.size(); ++i) {
    if(laid[i].domain == Laid_triangle::none || domains[laid[i].domain].kind() == Interpolation_domain::face) continue;
    const Interpolation_domain& e = domains[laid[i].domain];
    std::vector<std::size_t> tried;
    for(std::size_t piece = 0; piece < e.number_of_pieces(); ++piece) {
      const std::size_t r = e.piece(piece).rectangle;
      if(!unmeasured[r] || std::find(tried.begin(), tried.end(), r) != tried.end()) continue;
      tried.push_back(r);
      const Laid_triangle l = domains.lay_in(domains.face_domain(r), corners_of(parametrization.triangles[i]));
      if(l.domain != Laid_triangle::none) add(r, l, parametrization.triangles[i]);
    }
  }
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    for(unsigned k = 0; k < 4; ++k) {
      const double size = double(domain.rectangle(r).size[k % 2]);
      lengths[4 * r + k] = area[r] > 0 ? size * stretch[r][k % 2] / area[r] : 0.0;
    }
  }
  return lengths;
}

/// \ingroup PkgQuadDomainsRef
/// The interval of scales w for a target edge length `L` of the remesh: [1 / (1.1 L), 1.1 / L].
inline std::pair<double, double> scale_interval_for_edge_length(double L)
{
  if(!(L > 0) || !std::isfinite(L)) throw std::invalid_argument("the target edge length must be positive and finite");
  return {1.0 / (1.1 * L), 1.1 / L};
}

} // namespace Quad_domains
} // namespace CGAL

#endif
