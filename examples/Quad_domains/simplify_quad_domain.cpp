// The pipeline so far in a few lines: read a quad mesh, extract and simplify its graph of
// separatrices, optionally keeping creases.
// Usage: simplify_quad_domain [INPUT.off|.obj|.ply [CREASE_ANGLE]]  (default: a generated twisted cube)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>

#include "example_mesh.h"

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!example_mesh(argc, argv, mesh)) return 2;

  // Creases from a dihedral angle, frozen during simplification (Sec. 3.7).
  auto crease = mesh.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  const double angle = argc > 2 ? std::atof(argv[2]) : 60;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, angle, crease);

  const auto result = CGAL::simplify_quad_domain(
      mesh, QD::parameters::drift_weight(5.0)
                .feature_handling(QD::Feature_handling::freeze)
                .edge_is_constrained_map(crease));

  std::cout << "patches:   " << result.before.patches << " -> " << result.after.patches
            << " (floor " << result.initial_graph.patch_floor() << ")\n"
            << "crossings: " << result.before.crossings << " -> " << result.after.crossings << '\n'
            << "energy:    " << result.before.energy << " -> " << result.after.energy << " (drift "
            << result.after.drift << ")\n"
            << "cycles:    " << result.simplification.cycles << ", moves " << result.simplification.moves << '\n';
  // The layout is still made of rectangles only, and the energy went down.
  const bool ok = result.after.rectangular_patches == result.after.patches && result.after.energy <= result.before.energy;
  return ok ? 0 : 1;
}
