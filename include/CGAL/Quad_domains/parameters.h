// Named parameters of Quad_domains that chain with CGAL's in any order.
//
// CGAL 5.5.1 has no hook to add names to `CGAL::parameters`, so this header makes a class
// derived from `CGAL::Named_function_parameters` whose members are both CGAL's names and ours,
// and free functions for both in `CGAL::Quad_domains::parameters`. Start a chain there:
//   `CGAL::Quad_domains::parameters::drift_weight(5).edge_is_constrained_map(creases).max_moves(1000)`
// `get_parameter()` and `choose_parameter()` read them like CGAL's.
#ifndef CGAL_QUAD_DOMAINS_PARAMETERS_H
#define CGAL_QUAD_DOMAINS_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Quad_domains {

/// What the simplification does with crease separatrices (Sec. 3.7, 4.5).
enum class Feature_handling {
  none,   ///< creases are ignored
  freeze, ///< separatrices lying on creases are never deleted
  snap    ///< they may be deleted; the parametrization snaps creases back (Sec. 4.5)
};

/// Where the scan of opening moves starts after a successful cycle (DESIGN.md, section 2).
enum class Opening_scan {
  restart, ///< from the top of the list, the paper's reading
  resume   ///< after the separatrix whose opening succeeded
};

/// Which configurations a move is compared against (Sec. 3.6).
enum class Configuration_memory {
  whole_run, ///< all configurations seen during the simplification, the paper's reading
  per_cycle  ///< only those seen in the current cycle
};

/// How the moves from an open port are enumerated (Sec. 3.5, DESIGN.md section 2).
enum class Candidate_enumeration {
  corridors,  ///< walk the port's corridor over the rotation system; delete only wall separatrices
  mesh_search ///< the plain reference: a mesh-level search that may delete any separatrix
};

namespace internal_np {
#ifndef DOXYGEN_RUNNING // the names, listed in the comment of Named_function_parameters
#define QUAD_DOMAINS_add_named_parameter(X, Y, Z) enum X { Y };
#include <CGAL/Quad_domains/internal/parameters_interface.h>
#undef QUAD_DOMAINS_add_named_parameter
#endif
} // namespace internal_np

/// \ingroup PkgQuadDomainsRef
/// A chain of named parameters: a `CGAL::Named_function_parameters` (so every function of CGAL
/// reads it) whose member functions add both CGAL's names and the package's, in any order.
/// Start a chain with a function of `CGAL::Quad_domains::parameters`. The package's names:
/// - `drift_weight`, `field_direction_map`, `feature_handling`, `moves_per_cycle`, `max_class_spread`,
///   `slanted_crossings`, `max_moves`,
///   `time_limit`, `opening_scan`, `configuration_memory`, `candidate_enumeration`,
///   `retry_unchanged_openings`, `number_of_threads`, `cycle_visitor`, `progress`: the
///   simplification, see `simplify_separatrix_graph()`;
/// - `target_edge_length`, `scale_interval`, `snapping_distance`, `vertex_domain_point_map`,
///   `smoothing_progress`, `smoothing_aspect_weight`, `grid_patches`, `unfold_quads`: the domain, parametrization and remesh, see `CGAL::simplify_quad_domain()`.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_function_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  typedef CGAL::Named_function_parameters<T, Tag, Base> cgal_parameters; ///< the CGAL chain this one is
  typedef Named_function_parameters<T, Tag, Base> self;                  ///< this chain's type

  Named_function_parameters() : cgal_parameters() {} ///< the empty chain
  Named_function_parameters(const T& v) : cgal_parameters(v) {} ///< one parameter of value `v`
  Named_function_parameters(const T& v, const Base& b) : cgal_parameters(v, b) {} ///< `v` added to the chain `b`

#ifndef DOXYGEN_RUNNING // the names, listed in the comment of Named_function_parameters
#define CGAL_add_named_parameter(X, Y, Z)                                             \
  template <typename K>                                                               \
  Named_function_parameters<K, CGAL::internal_np::X, self> Z(const K& k) const        \
  {                                                                                   \
    return Named_function_parameters<K, CGAL::internal_np::X, self>(k, *this);        \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#endif

#ifndef DOXYGEN_RUNNING // the names, listed in the comment of Named_function_parameters
#define QUAD_DOMAINS_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                               \
  Named_function_parameters<K, internal_np::X, self> Z(const K& k) const              \
  {                                                                                   \
    return Named_function_parameters<K, internal_np::X, self>(k, *this);              \
  }
#include <CGAL/Quad_domains/internal/parameters_interface.h>
#undef QUAD_DOMAINS_add_named_parameter
#endif
};

namespace parameters {

inline Named_function_parameters<bool, CGAL::internal_np::all_default_t> default_values()
{
  return Named_function_parameters<bool, CGAL::internal_np::all_default_t>();
}

#ifndef DOXYGEN_RUNNING // the names, listed in the comment of Named_function_parameters
#define CGAL_add_named_parameter(X, Y, Z)                                             \
  template <typename K>                                                               \
  Named_function_parameters<K, CGAL::internal_np::X> Z(const K& k)                    \
  {                                                                                   \
    return Named_function_parameters<K, CGAL::internal_np::X>(k);                     \
  }
#include <CGAL/STL_Extension/internal/parameters_interface.h>
#undef CGAL_add_named_parameter
#endif

#ifndef DOXYGEN_RUNNING // the names, listed in the comment of Named_function_parameters
#define QUAD_DOMAINS_add_named_parameter(X, Y, Z)                                     \
  template <typename K>                                                               \
  Named_function_parameters<K, internal_np::X> Z(const K& k)                          \
  {                                                                                   \
    return Named_function_parameters<K, internal_np::X>(k);                           \
  }
#include <CGAL/Quad_domains/internal/parameters_interface.h>
#undef QUAD_DOMAINS_add_named_parameter
#endif

} // namespace parameters
} // namespace Quad_domains
} // namespace CGAL

#endif
