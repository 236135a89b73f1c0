// The graph stages alone: extracts the graph of separatrices of a quad mesh, walks its rotation
// system, then simplifies it (Sec. 3) without building a domain.
// Usage: extract_separatrix_graph [INPUT.off|.obj|.ply]  (default: a generated twisted cube)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>
#include "example_mesh.h"

#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

int main(int argc, char** argv)
{
  Mesh mesh;
  if(!example_mesh(argc, argv, mesh, 8, 1)) return 2;

  QD::Separatrix_graph<Mesh> graph = QD::extract_separatrix_graph(mesh);
  std::cout << "singular nodes: " << graph.number_of_singular_nodes() << '\n'
            << "crossings:      " << graph.number_of_crossings() << '\n'
            << "separatrices:   " << graph.number_of_separatrices() << '\n'
            << "patches:        " << graph.number_of_patches() << " ("
            << graph.number_of_rectangular_patches() << " rectangles)\n";

  // The ports of the first singular node, counter-clockwise, with where each arc leads.
  for(std::size_t n = 0; n < graph.number_of_nodes(); ++n) {
    if(graph.node(n).kind != QD::Node_kind::singular) continue;
    std::cout << "node " << n << " (valence " << graph.node(n).valence << "), ports counter-clockwise:\n";
    for(std::size_t d : graph.rotation(n))
      std::cout << "  arc " << graph.arc_of_dart(d) << " to node " << graph.dart_target(d) << ", patch on its left "
                << graph.dart_left_patch(d) << '\n';
    break;
  }

  // Euler's identity on a closed mesh: P = X + S + A - 2c + 2g (A: anchors of tori without singularities).
  const long expected = long(graph.number_of_crossings()) + graph.patch_floor();
  if(long(graph.number_of_patches()) != expected) return 1;

  // The simplification alone, in place: the same singular nodes and ports, fewer crossings.
  const std::size_t patches_before = graph.number_of_patches();
  const QD::Simplification_statistics st = QD::simplify_separatrix_graph(graph, QD::parameters::drift_weight(5.0));
  std::cout << "simplified in " << st.cycles << " cycles: " << patches_before << " -> " << graph.number_of_patches()
            << " patches, " << graph.number_of_crossings() << " crossings\n";
  return graph.number_of_rectangular_patches() == graph.number_of_patches() && graph.number_of_patches() <= patches_before ? 0 : 1;
}
