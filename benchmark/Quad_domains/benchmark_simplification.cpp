// Prints, per shared quad mesh (and per generated one), the graph before and after
// simplification with default settings (k = 5), the floor, the drift and the seconds.
// Usage: benchmark_simplification [DATA_DIR] [--opening-scan resume]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace QD = CGAL::Quad_domains;

static QD::Opening_scan scan = QD::Opening_scan::restart;

static void measure(const std::string& name, const Mesh& mesh)
{
  const auto r = CGAL::simplify_quad_domain(mesh, QD::parameters::opening_scan(scan));
  std::printf("%-26s %7zu %4zu %6zu %6zu %6zu %6zu %6ld %8.1f %6zu %7zu %9.3f\n", name.c_str(), std::size_t(num_faces(mesh)),
              r.initial_graph.number_of_singular_nodes(), r.before.crossings, r.before.patches, r.after.crossings,
              r.after.patches, r.initial_graph.patch_floor(), r.after.drift, r.simplification.cycles,
              r.simplification.moves, r.extraction_seconds + r.simplification_seconds);
  std::fflush(stdout);
}

int main(int argc, char** argv)
{
  std::string data = QUAD_DOMAINS_DATA_DIR;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--opening-scan") == 0 && i + 1 < argc) {
      scan = std::strcmp(argv[++i], "resume") == 0 ? QD::Opening_scan::resume : QD::Opening_scan::restart;
    } else {
      data = argv[i];
    }
  }
  std::printf("opening scan: %s\n", scan == QD::Opening_scan::resume ? "resume" : "restart");
  std::printf("%-26s %7s %4s %6s %6s %6s %6s %6s %8s %6s %7s %9s\n", "mesh", "faces", "S", "X", "P", "X'", "P'",
              "floor", "drift'", "cycles", "moves", "seconds");
  const std::filesystem::path dir = std::filesystem::path(data) / "quad";
  std::vector<std::filesystem::path> files;
  if(std::filesystem::is_directory(dir))
    for(const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
  else
    std::fprintf(stderr, "no shared data at %s: generated meshes only\n", dir.string().c_str());
  std::sort(files.begin(), files.end());
  for(const auto& f : files) {
    Mesh mesh;
    const QD::Input_report report = QD::read_quad_mesh(f.string(), mesh);
    if(report.has_errors()) {
      std::fprintf(stderr, "%s: %s\n", f.string().c_str(), report.first_error()->message.c_str());
      continue;
    }
    measure(f.filename().string(), mesh);
  }
  Mesh mesh;
  QD::make_twisted_cube(8, 1, mesh);
  measure("twisted_cube_8_1", mesh);
  QD::make_twisted_cube(16, 3, mesh);
  measure("twisted_cube_16_3", mesh);
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, mesh);
  measure("helical_torus_24x16", mesh);
  return 0;
}
