// Sec. 4 on every closed and open mesh of ../shared/data/quad and ../shared/data/wild below
// 10,000 faces (the larger ones are in benchmark_corpus): their own layouts (max_moves 0, so
// that the parametrization and remesh are judged apart from the simplification) at the default
// edge length and at half of it. Every invariant of the remesh re-derived (remesh_checks.h), no
// stage failing, and issue 16's bounds: no 3D bow tie and no quad folded in the parameter domain,
// the mean angle deviation at most max(10, input's + 1) degrees, the mean edge ratio at least
// min(0.60, input's - 0.05), and the distance between remesh and input both ways at most 0.5 %
// of the diagonal in RMS and 2 % at the maximum. Then the simplified layouts at the default
// settings, at both densities: every invariant, and no fold by either definition.
#include "remesh_checks.h"
#include "test_support.h"

#include <CGAL/Quad_domains/measure_surface_distance.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace quad_domains_test;

std::vector<std::string> corpus_files()
{
  std::vector<std::string> names;
  const std::filesystem::path data(QUAD_DOMAINS_DATA_DIR);
  for(const char* folder : {"quad", "wild"}) {
    if(!std::filesystem::is_directory(data / folder)) continue;
    for(const auto& file : sorted_files((data / folder).string())) {
      const std::string ext = file.extension().string();
      if(ext == ".obj" || ext == ".off" || ext == ".ply") names.push_back(std::string(folder) + "/" + file.filename().string());
    }
  }
  if(names.empty()) names.push_back(""); // one test, which skips (or fails in CI)
  return names;
}

// Every bound of issue 16 holds on the input's own layout. There every patch is mapped by its
// grid and neither smoothed nor sized again, so the remesh follows the input's quads; on the
// QuadriFlow meshes every patch is one quad, and the remesh unfolds the input's bow ties
// (cheburashka_qf3000 has 8) by moving the crossings. On the artist meshes a side class ties
// lengths up to 250 times apart, which the paper's sizing (a class's mean length) cannot square:
// the sizing fits the rectangles' shapes instead (Sizing_fit::shapes), without which capybara
// and pheasant miss the edge ratio at the default edge length and otter folds a quad at half.
class Corpus_mesh : public ::testing::TestWithParam<std::string>
{};

// Reads the corpus mesh `name` into `m`; false when it has 10,000 faces or more.
bool read_small_corpus_mesh(const std::string& name, Mesh& m)
{
  const std::string file = (std::filesystem::path(QUAD_DOMAINS_DATA_DIR) / name).string();
  EXPECT_FALSE(QD::read_quad_mesh(file, m).has_errors()) << file;
  return m.number_of_faces() > 0 && m.number_of_faces() < 10000;
}

TEST_P(Corpus_mesh, InputLayoutRemeshedAtTwoDensities)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  if(!read_small_corpus_mesh(GetParam(), m)) GTEST_SKIP() << GetParam() << ": 10,000 faces or more, measured by benchmark_corpus";
  const double diagonal = bbox_diagonal(m);
  for(double edge_factor : {1.0, 0.5}) {
    const std::string name = GetParam() + (edge_factor == 1.0 ? "" : ", half the edge length");
    SCOPED_TRACE(name);
    std::vector<QD::Domain_point> points;
    std::optional<QD::Quad_domain_result<Mesh>> result;
    ASSERT_NO_THROW(result.emplace(run_pipeline(m, edge_factor, points, nullptr, QD::Feature_handling::snap, 0)));
    const QD::Quad_domain_result<Mesh>& r = *result;
    ASSERT_TRUE(r.has_domain) << r.domain_error;
    EXPECT_EQ(r.after.patches, r.before.patches);
    const Remesh_check c = expect_valid_result(name, m, r, points);
    const QD::Surface_distance to = QD::surface_distance(m, r.remesh), from = QD::surface_distance(r.remesh, m);
    const QD::Quad_mesh_quality &q = c.quality, &in = c.input;
    std::cout << name << ": bow ties " << q.bow_ties << " (input " << in.bow_ties << "), folded in the domain "
              << r.remeshing.folded_in_domain << ", unmapped samples " << r.remeshing.unmapped_samples << ", fallbacks " << r.parametrization.fallback_rectangles.size()
              << ", grid maps " << r.parametrization.grid_rectangles.size()
              << "; distance input to remesh RMS " << 100 * to.rms / diagonal << " %, max " << 100 * to.max / diagonal
              << " %; remesh to input RMS " << 100 * from.rms / diagonal << " %, max " << 100 * from.max / diagonal << " %\n";
    // Every patch is mapped by its grid exactly where every_patch_is_a_grid() says so (a torus
    // of one patch glued to itself is not such a grid); sized by the shapes.
    const bool grids = r.parametrization.grid_rectangles.size() == r.domain.number_of_rectangles();
    EXPECT_EQ(QD::every_patch_is_a_grid(r.simplified_graph, r.domain), grids);
    EXPECT_EQ(r.sizing.fit, QD::Sizing_fit::shapes);
    EXPECT_EQ(q.bow_ties, 0u);
    EXPECT_EQ(r.remeshing.folded_in_domain, 0u);
    EXPECT_EQ(r.remeshing.unmapped_samples, 0u); // the input's own map covers every rectangle
    EXPECT_LE(q.angle_deviation_deg, (std::max)(10.0, in.angle_deviation_deg + 1));
    EXPECT_GE(q.edge_ratio, (std::min)(0.60, in.edge_ratio - 0.05));
    EXPECT_LE((std::max)(to.rms, from.rms), 0.005 * diagonal);
    EXPECT_LE((std::max)(to.max, from.max), 0.02 * diagonal);
  }
}

// The simplified layout at the default settings, at the default edge length and at half of it:
// every invariant of the remesh, and no 3D bow tie and no quad folded in the parameter domain.
// The strained strips of these layouts (a side class tying lengths far apart) fold a quad here
// and there at integer points, and one greedy unfolding search does not untie them all (by the
// least margin in 3D alone, aquadom, otter, elephant and bimba_qf10000 kept a bow tie or a fold
// in the domain); the remesh keeps the best of five (remesh_quad_domain.h). Angle deviation and
// edge ratio are printed against issue 16's bounds, which depend on the layout (issue 17).
TEST_P(Corpus_mesh, SimplifiedLayoutRemeshedWithoutFolds)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  if(!read_small_corpus_mesh(GetParam(), m)) GTEST_SKIP() << GetParam() << ": 10,000 faces or more, measured by benchmark_corpus";
  for(double edge_factor : {1.0, 0.5}) {
    const std::string name = GetParam() + (edge_factor == 1.0 ? "" : ", half the edge length");
    SCOPED_TRACE(name);
    std::vector<QD::Domain_point> points;
    std::optional<QD::Quad_domain_result<Mesh>> result;
    ASSERT_NO_THROW(result.emplace(run_pipeline(m, edge_factor, points)));
    const QD::Quad_domain_result<Mesh>& r = *result;
    ASSERT_TRUE(r.has_domain) << r.domain_error;
    EXPECT_LE(r.after.patches, r.before.patches);
    const Remesh_check c = expect_valid_result(name, m, r, points);
    const QD::Quad_mesh_quality &q = c.quality, &in = c.input;
    const bool within = q.angle_deviation_deg <= (std::max)(10.0, in.angle_deviation_deg + 1) &&
                        q.edge_ratio >= (std::min)(0.60, in.edge_ratio - 0.05);
    std::cout << name << ": " << r.before.patches << " -> " << r.after.patches << " patches, bow ties " << q.bow_ties
              << ", folded in the domain " << r.remeshing.folded_in_domain << ", moved samples " << r.remeshing.moved_samples
              << "; angle deviation " << q.angle_deviation_deg << " (input " << in.angle_deviation_deg << "), edge ratio "
              << q.edge_ratio << " (input " << in.edge_ratio << ")" << (within ? "" : ", outside issue 16's bounds") << "\n";
    EXPECT_EQ(q.bow_ties, 0u);
    EXPECT_EQ(r.remeshing.folded_in_domain, 0u);
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, Corpus_mesh, ::testing::ValuesIn(corpus_files()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           std::string s = info.param.empty() ? "no_shared_data" : info.param;
                           for(char& ch : s)
                             if(!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return s;
                         });

} // namespace
