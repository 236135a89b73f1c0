// Prints, per shared quad mesh (and per generated one), the graph before and after
// simplification with default settings (k = 5), the floor, the drift and the seconds of
// extraction plus simplification.
// Usage: benchmark_simplification [DATA_DIR] [--opening-scan resume] [--enumeration mesh-search] [--retry-all]
//                                 [--slanted-crossings]
#include "shared_meshes.h"

#include <CGAL/simplify_quad_domain.h>

#include <cstring>

namespace QD = CGAL::Quad_domains;
using quad_domains_benchmark::Mesh;

int main(int argc, char** argv)
{
  std::string data = QUAD_DOMAINS_DATA_DIR;
  QD::Opening_scan scan = QD::Opening_scan::restart;
  QD::Candidate_enumeration enumeration = QD::Candidate_enumeration::corridors;
  bool retry = false, slanted = false;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--opening-scan") == 0 && i + 1 < argc)
      scan = std::strcmp(argv[++i], "resume") == 0 ? QD::Opening_scan::resume : QD::Opening_scan::restart;
    else if(std::strcmp(argv[i], "--retry-all") == 0)
      retry = true;
    else if(std::strcmp(argv[i], "--slanted-crossings") == 0)
      slanted = true;
    else if(std::strcmp(argv[i], "--enumeration") == 0 && i + 1 < argc)
      enumeration = std::strcmp(argv[++i], "mesh-search") == 0 ? QD::Candidate_enumeration::mesh_search
                                                               : QD::Candidate_enumeration::corridors;
    else
      data = argv[i];
  }
  std::printf("opening scan: %s, enumeration: %s, failed openings: %s, slanted crossings (R1'): %s\n",
              scan == QD::Opening_scan::resume ? "resume" : "restart",
              enumeration == QD::Candidate_enumeration::corridors ? "corridors" : "mesh search",
              retry ? "retried in every scan" : "retried when their neighbourhood changed", slanted ? "yes" : "no");
  std::printf("%-26s %7s %4s %6s %6s %6s %6s %6s %8s %6s %7s %9s\n", "mesh", "faces", "S", "X", "P", "X'", "P'",
              "floor", "drift'", "cycles", "moves", "seconds");
  quad_domains_benchmark::for_each_mesh(data, [&](const std::string& name, const Mesh& mesh) {
    const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::opening_scan(scan).candidate_enumeration(enumeration).retry_unchanged_openings(retry).slanted_crossings(slanted));
    std::printf("%-26s %7zu %4zu %6zu %6zu %6zu %6zu %6ld %8.1f %6zu %7zu %9.3f\n", name.c_str(),
                std::size_t(num_faces(mesh)), r.initial_graph.number_of_singular_nodes(), r.before.crossings,
                r.before.patches, r.after.crossings, r.after.patches, r.initial_graph.patch_floor(), r.after.drift,
                r.simplification.cycles, r.simplification.moves, r.extraction_seconds + r.simplification_seconds);
    std::fflush(stdout);
  });
  return 0;
}
