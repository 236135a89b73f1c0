// Prints, per shared quad mesh (and per generated one), the whole pipeline with default
// settings: the domain, the remesh's quality next to the input's (the paper's Table 1: mean
// deviation of quad corners from 90 degrees, mean shortest / longest edge per quad), folded
// quads, samples moved to unfold quads, and the seconds of each stage. Then the same meshes with
// their creases (dihedral angle above 30 degrees) frozen in the simplification or snapped by the
// smoothing (Sec. 3.7, 4.5).
// Usage: benchmark_pipeline [DATA_DIR]
#include "shared_meshes.h"

#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Polygon_mesh_processing/detect_features.h>

namespace QD = CGAL::Quad_domains;
using quad_domains_benchmark::Mesh;

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : QUAD_DOMAINS_DATA_DIR;
  std::printf("%-24s %5s %7s %6s %6s %6s %6s %6s %5s | %7s %7s %6s %6s %6s %7s\n", "mesh", "rects", "quads", "angle",
              "angle'", "ratio", "ratio'", "folded", "moved", "extract", "simplif", "domain", "param", "remesh", "total");
  quad_domains_benchmark::for_each_mesh(data, [&](const std::string& name, const Mesh& mesh) {
    const auto r = CGAL::simplify_quad_domain(mesh);
    const QD::Quad_mesh_quality input = QD::measure_quad_mesh(mesh);
    const double total =
        r.extraction_seconds + r.simplification_seconds + r.domain_seconds + r.parametrization_seconds + r.remesh_seconds;
    if(!r.has_domain) {
      std::printf("%-24s no domain: %s\n", name.c_str(), r.domain_error.c_str());
      return;
    }
    const QD::Quad_mesh_quality& q = r.remesh_quality;
    std::printf("%-24s %5zu %7zu %6.2f %6.2f %6.3f %6.3f %6zu %5zu | %7.3f %7.3f %6.3f %6.3f %6.3f %7.3f\n", name.c_str(),
                r.domain.number_of_rectangles(), q.faces, input.angle_deviation_deg, q.angle_deviation_deg, input.edge_ratio,
                q.edge_ratio, q.folded_quads, r.remeshing.moved_samples, r.extraction_seconds, r.simplification_seconds, r.domain_seconds,
                r.parametrization_seconds, r.remesh_seconds, total);
    std::fflush(stdout);
  });
  std::printf("angle, ratio: the input's; angle', ratio': the remesh's; moved: samples moved off their integer points to\n"
              "unfold quads; param: parametrization and smoothing\n\n");

  std::printf("%-24s %7s | %-8s %5s %7s %6s %6s %6s %7s %8s\n", "mesh", "creases", "features", "rects", "quads", "angle'",
              "ratio'", "folded", "snapped", "residual");
  quad_domains_benchmark::for_each_mesh(data, [&](const std::string& name, const Mesh& input) {
    Mesh mesh = input;
    auto creases = mesh.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
    CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, 30, creases);
    std::size_t crease_edges = 0;
    for(auto e : mesh.edges()) crease_edges += creases[e] ? 1 : 0;
    if(crease_edges == 0) return;
    for(const QD::Feature_handling f : {QD::Feature_handling::freeze, QD::Feature_handling::snap}) {
      const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::feature_handling(f).edge_is_constrained_map(creases));
      const char* mode = f == QD::Feature_handling::freeze ? "freeze" : "snap";
      if(!r.has_domain) {
        std::printf("%-24s %7zu | %-8s no domain: %s\n", name.c_str(), crease_edges, mode, r.domain_error.c_str());
        continue;
      }
      const QD::Quad_mesh_quality& q = r.remesh_quality;
      std::printf("%-24s %7zu | %-8s %5zu %7zu %6.2f %6.3f %6zu %7zu %8.3f\n", name.c_str(), crease_edges, mode,
                  r.domain.number_of_rectangles(), q.faces, q.angle_deviation_deg, q.edge_ratio, q.folded_quads,
                  r.smoothing.snapped_edges, r.smoothing.snap_residual);
      std::fflush(stdout);
    }
  });
  std::printf("creases: edges above 30 degrees; snapped: crease edges matched to a side; residual: the largest\n"
              "distance of a snapped vertex to its side after smoothing, in quads of the remesh\n");
  return 0;
}
