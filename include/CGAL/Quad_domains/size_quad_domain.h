// Integer sizes of the domain's rectangles (Sec. 4.6): one length per class of sides that must
// be equal, fitted by least squares to measured lengths, then scaled by w and rounded to
// integers of at least 1, w chosen in an interval to make the rounding error least. The paper
// fits each class to the mean of its sides; where a class ties lengths far apart (artist
// meshes: a hundredfold), that mean stretches every short rectangle of the class;
// Sizing_fit::shapes (beyond the paper) fits the rectangles' shapes instead.
#ifndef CGAL_QUAD_DOMAINS_SIZE_QUAD_DOMAIN_H
#define CGAL_QUAD_DOMAINS_SIZE_QUAD_DOMAIN_H

#include <CGAL/Quad_domains/Interpolation_domain.h>
#include <CGAL/Quad_domains/Quad_domain.h>
#include <CGAL/Quad_domains/parametrize_over_quad_domain.h>
#include <CGAL/Quad_domains/parameters.h>

#include <CGAL/boost/graph/properties.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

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
/// How `size_quad_domain()` fits one length per side class to the measured side lengths.
enum class Sizing_fit {
  /// The paper's (Sec. 4.6): each class the mean of its sides' lengths.
  lengths,
  /// Beyond the paper: the rectangles' shapes. In logarithms x of the class lengths, per
  /// rectangle of width W and height H (the means of its opposite sides), x_u - x_v = log(W / H)
  /// and, with weight `shape_fit_size_weight`, x_u + x_v = log(W H), each weighted by W H;
  /// least squares, then all lengths scaled so that the remesh's mean edge length is the target's
  /// (per rectangle, about 2 l_u l_v edges of total length l_v W + l_u H). A rectangle then keeps
  /// its aspect even where its classes tie lengths far apart, and the density varies from
  /// rectangle to rectangle instead: the remesh's quads are squarer, but a thin
  /// rectangle along a curved strip (a fillet) gets fewer of them across, and the remesh cuts
  /// the curve more.
  /// The default of `CGAL::simplify_quad_domain()`.
  shapes
};

/// \ingroup PkgQuadDomainsRef
/// The weight of the size equations against the aspect equations in `Sizing_fit::shapes`
/// (measured on the corpus: 1 keeps the density nearly even but not the shapes; 0.1 and below
/// keep the shapes, at 0.03 best).
constexpr double shape_fit_size_weight = 0.03;

/// \ingroup PkgQuadDomainsRef
/// What sizing chose (Sec. 4.6).
struct Domain_sizing
{
  Sizing_fit fit = Sizing_fit::lengths; ///< how the class lengths were fitted
  double scale = 0;                 ///< w: integer size = round(w * length)
  double rounding_error = 0;        ///< mean over sides of ((size - w * length) / (w * length))^2
  std::vector<double> class_lengths; ///< the fitted length of each side class (`Sizing_fit`)
  std::vector<std::size_t> class_sizes; ///< the integer size of each side class
  /// Per side class, its longest side's length over its shortest's (sides of length 0, not
  /// measured, left out): how far the layout ties together lengths that differ on the surface,
  /// which no sizing can satisfy.
  std::vector<double> class_spreads;
  double largest_class_spread = 1; ///< the largest of them
};

namespace internal {

// The class lengths of `Sizing_fit::shapes` (see there). Classes no rectangle measures keep
// `mean_lengths` (a faint pull on every class keeps the system regular); the means are also
// the answer if the system cannot be solved.
inline std::vector<double> shape_fitted_class_lengths(const Quad_domain& domain, const std::vector<double>& side_lengths,
                                                      const std::vector<double>& mean_lengths, double size_weight)
{
  const std::size_t n = domain.number_of_side_classes();
  std::vector<Eigen::Triplet<double>> entries;
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(n));
  // Adds weight * (sum of coef * x - target)^2.
  auto add_row = [&](std::vector<std::pair<std::size_t, double>> row, double target, double weight) {
    for(const auto& a : row) {
      rhs(Eigen::Index(a.first)) += weight * a.second * target;
      for(const auto& b : row) entries.emplace_back(Eigen::Index(a.first), Eigen::Index(b.first), weight * a.second * b.second);
    }
  };
  // Each rectangle's width and height (the means of its opposite sides), both positive if measured.
  std::vector<std::array<double, 2>> extent(domain.number_of_rectangles());
  double total_area = 0, measured = 0;
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    extent[r] = {{0.5 * (side_lengths[4 * r] + side_lengths[4 * r + 2]), 0.5 * (side_lengths[4 * r + 1] + side_lengths[4 * r + 3])}};
    if(extent[r][0] > 0 && extent[r][1] > 0) total_area += extent[r][0] * extent[r][1], measured += 1;
  }
  const double unit = measured > 0 ? total_area / measured : 1.0; // weights relative to the mean rectangle
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const double w = extent[r][0], h = extent[r][1];
    if(!(w > 0 && h > 0)) continue;
    const std::size_t a = domain.side_class({r, 0}), b = domain.side_class({r, 1});
    add_row({{a, 1.0}, {b, -1.0}}, std::log(w / h), w * h / unit);
    add_row({{a, 1.0}, {b, 1.0}}, std::log(w * h), size_weight * w * h / unit);
  }
  double mean = 0, positive = 0;
  for(double l : mean_lengths)
    if(l > 0) mean += l, positive += 1;
  mean = positive > 0 ? mean / positive : 1.0;
  for(std::size_t c = 0; c < n; ++c) add_row({{c, 1.0}}, std::log(mean_lengths[c] > 0 ? mean_lengths[c] : mean), 1e-6);
  Eigen::SparseMatrix<double> m(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  m.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(m);
  const Eigen::VectorXd x = solver.info() == Eigen::Success ? Eigen::VectorXd(solver.solve(rhs)) : Eigen::VectorXd();
  if(solver.info() != Eigen::Success || !x.allFinite()) return mean_lengths;
  std::vector<double> lengths(n);
  for(std::size_t c = 0; c < n; ++c) lengths[c] = std::exp(x(Eigen::Index(c)));
  // Scaled so that the remesh's mean edge length is the measured one at w = 1 (the target's):
  // a rectangle of width W, height H and class lengths a, b has about 2 a b edges, of total
  // length b W + a H.
  double along = 0, edges = 0;
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r) {
    const double w = extent[r][0], h = extent[r][1];
    if(!(w > 0 && h > 0)) continue;
    const double a = lengths[domain.side_class({r, 0})], b = lengths[domain.side_class({r, 1})];
    along += b * w + a * h;
    edges += 2 * a * b;
  }
  if(along > 0 && edges > 0)
    for(double& l : lengths) l *= along / edges;
  return lengths;
}

} // namespace internal

/// \ingroup PkgQuadDomainsRef
/// Per side class of `domain`, its longest side's length in `side_lengths`
/// (`side_lengths[4 * rectangle + side]`) over its shortest's, sides of length 0 left out (1 for
/// a class without a measured side): how far apart the layout ties lengths that one integer size
/// must serve.
inline std::vector<double> class_spreads(const Quad_domain& domain, const std::vector<double>& side_lengths)
{
  CGAL_precondition(side_lengths.size() == 4 * domain.number_of_rectangles());
  const std::size_t n = domain.number_of_side_classes();
  std::vector<double> shortest(n, std::numeric_limits<double>::infinity()), longest(n, 0), spreads(n, 1);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      const std::size_t c = domain.side_class({r, k});
      const double length = side_lengths[4 * r + k];
      if(length > 0) shortest[c] = (std::min)(shortest[c], length);
      longest[c] = (std::max)(longest[c], length);
    }
  for(std::size_t c = 0; c < n; ++c) spreads[c] = longest[c] > 0 ? longest[c] / shortest[c] : 1.0;
  return spreads;
}

/// \ingroup PkgQuadDomainsRef
/// Sizes of the side classes of `domain` from a measured length per rectangle side
/// (`side_lengths[4 * rectangle + side]`): each class gets a length fitted as `fit` says (the
/// mean of its sides with `Sizing_fit::lengths`); the sizes are round(w * length), at least 1,
/// with w among `samples` evenly spaced values of [w_min, w_max] giving the least mean squared
/// relative rounding error (the smallest such w on ties). Sets the sizes of `domain`.
inline Domain_sizing size_quad_domain(Quad_domain& domain, const std::vector<double>& side_lengths, double w_min,
                                      double w_max, std::size_t samples = 1001, Sizing_fit fit = Sizing_fit::lengths)
{
  if(!(w_min > 0) || !(w_max >= w_min) || !std::isfinite(w_max))
    throw std::invalid_argument("the interval of scales must satisfy 0 < w_min <= w_max < infinity");
  CGAL_precondition(side_lengths.size() == 4 * domain.number_of_rectangles());
  const std::size_t n = domain.number_of_side_classes();
  Domain_sizing s;
  s.fit = fit;
  s.class_lengths.assign(n, 0);
  std::vector<double> members(n, 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) {
      const std::size_t c = domain.side_class({r, k});
      s.class_lengths[c] += side_lengths[4 * r + k];
      members[c] += 1;
    }
  for(std::size_t c = 0; c < n; ++c) s.class_lengths[c] /= members[c];
  s.class_spreads = class_spreads(domain, side_lengths);
  for(double spread : s.class_spreads) s.largest_class_spread = (std::max)(s.largest_class_spread, spread);
  if(fit == Sizing_fit::shapes)
    s.class_lengths = internal::shape_fitted_class_lengths(domain, side_lengths, s.class_lengths, shape_fit_size_weight);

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
/// The number of edges of the input mesh along each side of each rectangle of `domain` (built
/// from `graph`), `counts[4 * rectangle + side]`, as side lengths for `size_quad_domain()`:
/// the spread of a side class in edges is 1 on the input's own layout (its grid ties sides of
/// equal numbers of edges) and, after simplification, the strain the simplification made (what
/// the shape guard `max_class_spread` of `simplify_separatrix_graph()` bounds).
template <class PolygonMesh>
std::vector<double> side_edge_counts(const Quad_domain& domain, const Separatrix_graph<PolygonMesh>& graph)
{
  std::vector<double> counts(4 * domain.number_of_rectangles(), 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4; ++k) counts[4 * r + k] = double(graph.arc(domain.rectangle(r).darts[k] / 2).halfedges.size());
  return counts;
}

/// \ingroup PkgQuadDomainsRef
/// Per rectangle of `domain`, for its sides 0 and 2 and for its sides 1 and 3, the longer one's
/// length in `side_lengths` (`side_lengths[4 * rectangle + side]`) over the shorter one's, 1 where
/// either is 0. With `surface_side_lengths()`: how far the layout made each patch from a rectangle,
/// whose opposite sides get one integer size (Sec. 4.6); a class's spread bounds the ratios of its
/// rectangles.
inline std::vector<std::array<double, 2>> opposite_side_ratios(const Quad_domain& domain, const std::vector<double>& side_lengths)
{
  CGAL_precondition(side_lengths.size() == 4 * domain.number_of_rectangles());
  std::vector<std::array<double, 2>> ratios(domain.number_of_rectangles(), {{1, 1}});
  for(std::size_t r = 0; r < ratios.size(); ++r)
    for(unsigned k = 0; k < 2; ++k) {
      const double a = side_lengths[4 * r + k], b = side_lengths[4 * r + k + 2];
      if(a > 0 && b > 0) ratios[r][k] = (std::max)(a, b) / (std::min)(a, b);
    }
  return ratios;
}

/// \ingroup PkgQuadDomainsRef
/// The length of each rectangle side of `domain` on the surface as `parametrization` maps it
/// (`side_lengths[4 * rectangle + side]`): the rectangle's size along the side times the mean
/// stretch along that direction of the triangles mapped into the rectangle alone (weighted by their area
/// in the domain): those laid in its Face domain. When there are none (a rectangle one unit wide
/// whose triangles all reach across it and are laid in Edge domains), on a mesh with boundaries
/// (`Quad_domain::has_boundary()`: an unglued side), where such strips along the boundary are
/// common, those triangles that its Face domain holds measure it instead; a side still
/// unmeasured takes the mean of its class's measured sides (the length of its arc on the surface,
/// `surface_side_lengths()`, if its class has none), so that it does not pull its class's mean
/// down. Sizing again from these (Sec. 4.6) follows the parametrization as the smoothing moved
/// it, instead of the separatrices' staircases on the mesh.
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
  // A side that no triangle measures takes the mean of its class's measured sides (its arc's
  // length where none is measured): a length 0 would count in the class's mean and shrink every
  // rectangle of it (on the artist meshes of data/wild, 60 % of the sides, and the remesh's edges
  // came out twice the target's).
  std::vector<double> sum(domain.number_of_side_classes(), 0), count(domain.number_of_side_classes(), 0);
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4 && area[r] > 0; ++k) {
      const std::size_t c = domain.side_class({r, k});
      lengths[4 * r + k] = double(domain.rectangle(r).size[k % 2]) * stretch[r][k % 2] / area[r];
      sum[c] += lengths[4 * r + k];
      count[c] += 1;
    }
  std::vector<double> arcs;
  for(std::size_t r = 0; r < domain.number_of_rectangles(); ++r)
    for(unsigned k = 0; k < 4 && !(area[r] > 0); ++k) {
      const std::size_t c = domain.side_class({r, k});
      if(count[c] > 0) lengths[4 * r + k] = sum[c] / count[c];
      else {
        if(arcs.empty()) arcs = surface_side_lengths(domain, graph, np);
        lengths[4 * r + k] = arcs[4 * r + k];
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
