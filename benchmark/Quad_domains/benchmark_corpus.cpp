// The whole pipeline on every mesh of DATA_DIR/quad and DATA_DIR/wild, in three runs each:
// default settings, half the default edge length, and no simplification (max_moves 0: the
// input's own layout, so that Sec. 4 is judged apart from Sec. 3). Each run in its own child
// process, so that its peak memory is its own. Per run: patches before and after, the floor,
// the largest side-class spread, the remesh's quads, folded quads (a corner turned, a 3D bow
// tie, folded in the parameter domain), angle deviation and edge ratio of the input and of the
// remesh, the distance between remesh and input both ways (Metro's, in % of the bounding-box
// diagonal), seconds per stage, peak memory, rectangles mapped by the fallback, and whether the
// run meets issue 16's bounds.
// Usage: benchmark_corpus [DATA_DIR [NAME ...]]   (NAME: only the meshes whose file name starts so)
#include "shared_meshes.h"

#include <CGAL/simplify_quad_domain.h>
#include <CGAL/Quad_domains/measure_surface_distance.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace QD = CGAL::Quad_domains;
using quad_domains_benchmark::Mesh;

namespace {

struct Run
{
  const char* name;
  double edge_factor;
  bool simplify;
};
const Run runs[] = {{"default", 1.0, true}, {"half", 0.5, true}, {"moves0", 1.0, false}};

double mean_edge_length(const Mesh& m)
{
  double total = 0;
  for(auto e : m.edges()) total += std::sqrt(CGAL::squared_distance(m.point(m.source(m.halfedge(e))), m.point(m.target(m.halfedge(e)))));
  return m.number_of_edges() > 0 ? total / double(m.number_of_edges()) : 1.0;
}

// What issue 16 asks of a remesh, as a word: "ok", or the first bound it misses.
std::string verdict(const QD::Quad_domain_result<Mesh>& r, const QD::Surface_distance& ab, const QD::Surface_distance& ba,
                    double diagonal, bool judge_distance)
{
  const QD::Quad_mesh_quality &q = r.remesh_quality, &in = r.input_quality;
  if(q.bow_ties > 0 || r.remeshing.folded_in_domain > 0) return "folded";
  if(q.angle_deviation_deg > (std::max)(10.0, in.angle_deviation_deg + 1)) return "angle";
  if(q.edge_ratio < (std::min)(0.60, in.edge_ratio - 0.05)) return "ratio";
  if(judge_distance && ((std::max)(ab.rms, ba.rms) > 0.005 * diagonal || (std::max)(ab.max, ba.max) > 0.02 * diagonal))
    return "distance";
  return "ok";
}

void run_one(const std::string& name, const Mesh& mesh, const Run& run)
{
  const double length = run.edge_factor * mean_edge_length(mesh);
  auto np = QD::parameters::target_edge_length(length);
  const auto r = run.simplify ? CGAL::simplify_quad_domain(mesh, np) : CGAL::simplify_quad_domain(mesh, np.max_moves(0));
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  const double peak = double(u.ru_maxrss) / 1024.0;
  const auto box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
  std::printf("%-28s %-7s %6zu %6zu %5s", name.c_str(), run.name, r.before.patches, r.after.patches,
              r.initial_graph.number_of_boundary_loops() == 0 ? std::to_string(r.initial_graph.patch_floor()).c_str() : "-");
  if(!r.has_domain) {
    std::printf("  no domain: %s\n", r.domain_error.c_str());
    return;
  }
  const std::size_t samples = (std::max)(std::size_t(100000), 10 * std::size_t(num_faces(mesh)));
  const QD::Surface_distance ab = QD::surface_distance(mesh, r.remesh, samples), ba = QD::surface_distance(r.remesh, mesh, samples);
  const QD::Quad_mesh_quality &q = r.remesh_quality, &in = r.input_quality;
  std::printf(" %7.1f %7zu %4zu %4zu %4zu %4zu | %5.2f %5.2f %5.3f %5.3f | %5.3f %5.2f %5.3f %5.2f | %6.2f %7.2f %6.2f %6.2f %6.2f %7.0f | %s\n",
              r.sizing.largest_class_spread, q.faces, r.parametrization.fallback_rectangles.size(), q.folded_quads, q.bow_ties,
              r.remeshing.folded_in_domain, in.angle_deviation_deg, q.angle_deviation_deg, in.edge_ratio, q.edge_ratio,
              100 * ab.rms / diagonal, 100 * ab.max / diagonal, 100 * ba.rms / diagonal, 100 * ba.max / diagonal, r.extraction_seconds,
              r.simplification_seconds, r.domain_seconds, r.parametrization_seconds, r.remesh_seconds, peak,
              verdict(r, ab, ba, diagonal, !run.simplify).c_str());
}

} // namespace

int main(int argc, char** argv)
{
  const std::string data = argc > 1 ? argv[1] : QUAD_DOMAINS_DATA_DIR;
  std::vector<std::string> only(argv + (argc > 2 ? 2 : argc), argv + argc);
  std::printf("corpus: every mesh of %s/quad and %s/wild; runs: default settings, half the edge length, max_moves 0\n",
              data.c_str(), data.c_str());
  std::printf("%-28s %-7s %6s %6s %5s %7s %7s %4s %4s %4s %4s | %5s %5s %5s %5s | %5s %5s %5s %5s | %6s %7s %6s %6s %6s %7s | %s\n",
              "mesh", "run", "P", "P'", "floor", "spread", "quads", "fb", "fold", "bow", "dom", "ang_i", "ang", "rat_i", "rat",
              "rms>", "max>", "rms<", "max<", "extr_s", "simpl_s", "dom_s", "param_s", "mesh_s", "peak_MB", "verdict");
  std::fflush(stdout);
  std::vector<std::filesystem::path> files;
  for(const char* folder : {"quad", "wild"}) {
    const std::filesystem::path dir = std::filesystem::path(data) / folder;
    if(!std::filesystem::is_directory(dir)) continue;
    for(const auto& e : std::filesystem::directory_iterator(dir)) {
      const std::string ext = e.path().extension().string(), file = e.path().filename().string();
      bool wanted = only.empty();
      for(const std::string& o : only) wanted = wanted || file.rfind(o, 0) == 0;
      if((ext == ".obj" || ext == ".off" || ext == ".ply") && wanted) files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  int failures = 0;
  for(const auto& file : files)
    for(const Run& run : runs) {
      const pid_t pid = fork();
      if(pid == 0) {
        Mesh mesh;
        const QD::Input_report report = QD::read_quad_mesh(file.string(), mesh);
        if(report.has_errors()) {
          std::printf("%-28s %-7s unreadable: %s\n", file.filename().string().c_str(), run.name, report.first_error()->message.c_str());
          std::exit(1);
        }
        try {
          run_one(file.filename().string(), mesh, run);
        } catch(const std::exception& e) {
          std::printf("  failed: %s\n", e.what());
          std::exit(1);
        }
        std::fflush(stdout);
        std::exit(0);
      }
      int status = 0;
      if(pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) ++failures;
      std::fflush(stdout);
    }
  std::printf("P, P': patches before and after; spread: largest side-class spread; fb: rectangles mapped by Tutte's map;\n"
              "fold: quads with a corner turned; bow: 3D bow ties; dom: quads folded in the parameter domain;\n"
              "ang, rat: angle deviation (degrees) and edge ratio, _i of the input; rms>, max>: input to remesh, rms<, max<:\n"
              "remesh to input, in %% of the bounding-box diagonal (points sampled uniformly on the faces); peak_MB: the\n"
              "run's peak resident memory; verdict: issue 16's bounds (0 bow ties and 0 folded in the domain, angle at most\n"
              "max(10, input's + 1), ratio at least min(0.60, input's - 0.05), and with max_moves 0 the distances at most\n"
              "0.5 %% RMS and 2 %% max) or the first one missed. %d runs failed.\n", failures);
  return failures == 0 ? 0 : 1;
}
