// Creases two ways (Sec. 3.7 and 4.5): frozen, the separatrices on creases stay in the graph;
// snapped, the simplification may delete them and the smoothing pulls the creases back onto the
// sides of the domain's rectangles. On the generated twisted cube both keep the cube's crease
// separatrices anyway; on ../shared/data/quad/fandisk_quad.off at 30 degrees freezing keeps 94
// patches where snapping gets down to 66 (ctest runs both when the shared meshes are there).
// Usage: creases_frozen_vs_snapped [INPUT.off|.obj|.ply [CREASE_ANGLE]]  (default: a generated twisted cube, 60)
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
  auto crease = mesh.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, argc > 2 ? std::atof(argv[2]) : 60.0, crease);

  std::size_t patches[2] = {0, 0};
  for(QD::Feature_handling features : {QD::Feature_handling::freeze, QD::Feature_handling::snap}) {
    const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::feature_handling(features).edge_is_constrained_map(crease));
    const bool frozen = features == QD::Feature_handling::freeze;
    std::size_t kept = 0; // crease separatrices left in the simplified graph
    for(const auto& s : r.simplified_graph.separatrices()) kept += s.on_crease ? 1 : 0;
    std::cout << (frozen ? "frozen:  " : "snapped: ") << r.before.patches << " -> " << r.after.patches << " patches, "
              << kept << " crease separatrices kept";
    if(r.has_domain)
      std::cout << ", " << r.smoothing.snapped_edges << " crease edges snapped; remesh " << r.remesh_quality.faces
                << " quads, " << r.remesh_quality.angle_deviation_deg << " degrees from right angles";
    std::cout << '\n';
    if(!r.has_domain) return 1;
    patches[frozen ? 0 : 1] = r.after.patches;
  }
  // Freezing constrains the simplification: never fewer patches than without.
  return patches[0] >= patches[1] ? 0 : 1;
}
