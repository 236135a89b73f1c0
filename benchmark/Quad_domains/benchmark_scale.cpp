// How graph extraction and simplification grow with the mesh: twisted cubes (twist 1) from
// about 10k to 1M quads, each run in a child process so that its peak memory is its own.
// Prints quads, crossings and patches before and after, cycles and moves, the seconds of generation, extraction
// and simplification, and the peak resident memory after extraction and at the end.
// Usage: benchmark_scale [QUADS ...]   (default: 10000 30000 100000 300000 1000000)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace QD = CGAL::Quad_domains;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_inexact_constructions_kernel::Point_3> Mesh;

namespace {

double peak_mb()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0; // kilobytes on Linux
}

// One row, in this (child) process.
void run(std::size_t target)
{
  typedef std::chrono::steady_clock Clock;
  auto seconds = [](Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
  const std::size_t n = (std::max)(std::size_t(4), std::size_t(std::ceil(std::sqrt(double(target) / 6.0))));
  const auto t0 = Clock::now();
  Mesh mesh;
  QD::make_twisted_cube(n, 1, mesh);
  const auto t1 = Clock::now();
  QD::Separatrix_graph<Mesh> g = QD::extract_separatrix_graph(mesh);
  const auto t2 = Clock::now();
  const double extraction_mb = peak_mb();
  const std::size_t crossings = g.number_of_crossings(), patches = g.number_of_patches();
  const QD::Simplification_statistics st = QD::simplify_separatrix_graph(g);
  const auto t3 = Clock::now();
  std::printf("%4zu/1 %9zu %9zu %9zu %6zu %6zu %7zu %7zu %8.2f %10.2f %14.2f %9.0f %9.0f\n", n, std::size_t(num_faces(mesh)),
              crossings, patches, g.number_of_crossings(), g.number_of_patches(), st.cycles, st.moves, seconds(t0, t1),
              seconds(t1, t2), seconds(t2, t3), extraction_mb, peak_mb());
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  std::vector<std::size_t> targets;
  for(int i = 1; i < argc; ++i) targets.push_back(std::strtoull(argv[i], nullptr, 10));
  if(targets.empty()) targets = {10000, 30000, 100000, 300000, 1000000};
  std::printf("twisted cubes N/1 (6 N^2 quads); peak resident memory after extraction and at the end\n");
  std::printf("%6s %9s %9s %9s %6s %6s %7s %7s %8s %10s %14s %9s %9s\n", "cube", "quads", "crossings", "patches", "X'",
              "P'", "cycles", "moves", "gen_s", "extract_s", "simplify_s", "peak_MB", "peak'_MB");
  std::fflush(stdout);
  int failures = 0;
  for(std::size_t target : targets) {
    const pid_t pid = fork();
    if(pid == 0) {
      run(target);
      std::exit(0);
    }
    int status = 0;
    if(pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::printf("%6s %9zu   failed\n", "-", target);
      ++failures;
    }
  }
  return failures == 0 ? 0 : 1;
}
