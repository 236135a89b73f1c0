// Drift and extension of separatrices on a quad mesh (Sec. 3.2, 3.8, DESIGN.md section 2).
#ifndef CGAL_QUAD_DOMAINS_SEPARATRIX_ENERGY_H
#define CGAL_QUAD_DOMAINS_SEPARATRIX_ENERGY_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>
#include <CGAL/Quad_domains/parameters.h>

#include <CGAL/Kernel/global_functions_3.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// Extension and drift of a line, in units of the mesh's mean edge length.
struct Separatrix_measure
{
  double extension = 0; ///< sum of |e| cos(theta) over the edges
  double drift = 0;     ///< sum of |e| |sin(theta)| over the edges
  /// The energy `k * drift + extension`, for drift weight `k`.
  double energy(double k) const { return k * drift + extension; }
  /// Adds the extension and drift of `o` (measures add up along a chain).
  Separatrix_measure& operator+=(const Separatrix_measure& o)
  {
    extension += o.extension;
    drift += o.drift;
    return *this;
  }
};

/// The per-edge terms of the energy `k * drift + extension` (Sec. 3.2).
///
/// A separatrix on a quad mesh is a chain of edges, each either an F step (along its reference
/// direction) or an S step (transverse to it). With theta the angle between an edge and the
/// reference direction, an edge of length |e| adds |e| cos(theta) to the extension and
/// |e| |sin(theta)| to the drift; lengths are divided by the mean edge length. With the field
/// induced by the quad edges (the default) theta is 0 for F steps and 90 degrees for S steps.
/// With a field given per face (one direction of the cross, `field_direction_map`), alpha is the
/// angle between the edge and the nearest direction of the cross, averaged over the edge's
/// faces; then theta = alpha for F steps and 90 degrees - alpha for S steps.
template <class PolygonMesh>
class Separatrix_energy
{
  typedef boost::graph_traits<PolygonMesh> GT;

public:
  /// A halfedge of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  /// Computes the terms of every edge of `mesh` for drift weight `k`; `index` must be the indices of `mesh`,
  /// and both must outlive the object. Edges shorter than 1/1000 of the mean length count as that long.
  /// The named parameters are those of `simplify_separatrix_graph()` for the energy:
  /// \cgalNamedParamsBegin
  ///   \cgalParamNBegin{vertex_point_map}
  ///     \cgalParamDescription{the points of the vertices of `mesh`}
  ///     \cgalParamType{a model of `ReadablePropertyMap` with
  ///       `boost::graph_traits<PolygonMesh>::vertex_descriptor` as key type and a CGAL `Point_3` as value type}
  ///     \cgalParamDefault{the mesh's points\, `get_const_property_map(CGAL::vertex_point\, mesh)`}
  ///   \cgalParamNEnd
  ///   \cgalParamNBegin{field_direction_map}
  ///     \cgalParamDescription{one direction of the cross field per face\, against which the drift and
  ///       extension of each edge are measured}
  ///     \cgalParamType{a face property map of `Vector_3`: a model of `ReadablePropertyMap` with
  ///       `boost::graph_traits<PolygonMesh>::face_descriptor` as key type and the `Vector_3` of the
  ///       kernel of the vertex points as value type}
  ///     \cgalParamDefault{the field induced by the quad edges}
  ///   \cgalParamNEnd
  /// \cgalNamedParamsEnd
  template <class NamedParameters>
  Separatrix_energy(const PolygonMesh& mesh, const internal::Mesh_indices<PolygonMesh>& index, double k,
                    const NamedParameters& np)
    : mesh_(&mesh), index_(&index), k_(k)
  {
    using CGAL::parameters::get_parameter;
    const auto vpm = internal::vertex_point_map(mesh, np);
    typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
    typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
    typedef typename Kernel::Vector_3 Vector;

    std::vector<double> length(index.halfedge_bound(), 0);
    double total = 0;
    std::size_t n = 0;
    for(auto e : edges(mesh)) {
      const halfedge_descriptor h = halfedge(e, mesh);
      const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(get(vpm, source(h, mesh)), get(vpm, target(h, mesh)))));
      length[index(h)] = length[index(opposite(h, mesh))] = l;
      total += l;
      ++n;
    }
    // Zero-length edges (a warning on input) still cost something, so no path is free.
    mean_length_ = n > 0 && total > 0 ? total / double(n) : 1.0;
    const double floor_length = 1e-3 * mean_length_;

    f_.assign(index.halfedge_bound(), Separatrix_measure());
    s_.assign(index.halfedge_bound(), Separatrix_measure());
    const auto field = get_parameter(np, internal_np::field_direction);
    for(auto e : edges(mesh)) {
      const halfedge_descriptor h = halfedge(e, mesh);
      const double l = (std::max)(length[index(h)], floor_length) / mean_length_;
      double alpha = 0;
      if constexpr(!std::is_same<std::decay_t<decltype(field)>, CGAL::internal_np::Param_not_found>::value) {
        const Vector d = get(vpm, target(h, mesh)) - get(vpm, source(h, mesh));
        double sum = 0;
        int faces_seen = 0;
        for(halfedge_descriptor side : {h, opposite(h, mesh)}) {
          if(is_border(side, mesh)) continue;
          const auto f = face(side, mesh);
          const Vector normal = CGAL::Polygon_mesh_processing::compute_face_normal(f, mesh, CGAL::parameters::vertex_point_map(vpm));
          const Vector u = get(field, f);
          const Vector w = CGAL::cross_product(normal, u);
          const double a = std::atan2(std::abs(CGAL::to_double(d * w)), std::abs(CGAL::to_double(d * u)));
          sum += (std::min)(a, 1.5707963267948966 - a); // nearest of the four directions
          ++faces_seen;
        }
        alpha = faces_seen > 0 ? sum / faces_seen : 0;
      }
      const Separatrix_measure along{l * std::cos(alpha), l * std::sin(alpha)};
      const Separatrix_measure across{l * std::sin(alpha), l * std::cos(alpha)};
      f_[index(h)] = f_[index(opposite(h, mesh))] = along;
      s_[index(h)] = s_[index(opposite(h, mesh))] = across;
    }
  }

  /// The drift weight `k`.
  double k() const { return k_; }
  /// The mean edge length of the mesh, the unit of the terms (1 if the mesh has no edge of nonzero length).
  double mean_edge_length() const { return mean_length_; }
  /// Terms of `h` as an F step (the same for both halfedges of an edge).
  const Separatrix_measure& along(halfedge_descriptor h) const { return f_[(*index_)(h)]; }
  /// Terms of `h` as an S step (the same for both halfedges of an edge).
  const Separatrix_measure& across(halfedge_descriptor h) const { return s_[(*index_)(h)]; }
  /// Energy of `h` as an F step: `along(h).energy(k())`.
  double cost_along(halfedge_descriptor h) const { return along(h).energy(k_); }
  /// Energy of `h` as an S step: `across(h).energy(k())`.
  double cost_across(halfedge_descriptor h) const { return across(h).energy(k_); }

  /// Measures a chain: a step that turns after an F step is an S step, the turn back after it is F.
  /// Along the boundary every step is an F step: the boundary is the field's own line there.
  template <class HalfedgeRange>
  Separatrix_measure measure(const HalfedgeRange& chain) const
  {
    Separatrix_measure m;
    bool transverse = false;
    halfedge_descriptor prev = GT::null_halfedge();
    for(halfedge_descriptor h : chain) {
      if(prev != GT::null_halfedge() && h != internal::straight_ahead(prev, *mesh_) &&
         !(is_border_edge(prev, *mesh_) && is_border_edge(h, *mesh_)))
        transverse = !transverse;
      m += transverse ? across(h) : along(h);
      prev = h;
    }
    return m;
  }

private:
  const PolygonMesh* mesh_;
  const internal::Mesh_indices<PolygonMesh>* index_;
  double k_;
  double mean_length_ = 1;
  std::vector<Separatrix_measure> f_, s_;
};

} // namespace Quad_domains
} // namespace CGAL

#endif
