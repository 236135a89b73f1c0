// Graph simplification (Sec. 3.2-3.7): invariants after every cycle, recomputed from scratch;
// the paper's results on its own meshes; creases; budgets; determinism; the tool.
#include "graph_checks.h"
#include "test_support.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/simplify_quad_domain.h>

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>
#include <CGAL/Quad_domains/simplify_separatrix_graph.h>

#include <array>
#include <iostream>
#include <set>

namespace {

using namespace quad_domains_test;
namespace QD = CGAL::Quad_domains;
typedef std::vector<halfedge_descriptor> Chain;

// Everything that must hold after a cycle: R1-R4, the same singular nodes with every port
// used exactly once, the boundary separatrices split exactly at the boundary nodes, all
// patches rectangles, P = X + B/2 + S - 2c + 2g on a closed mesh (B ends free on the
// boundary), P - X - B/2 as in the input on any mesh, and a lower energy.
struct Cycle_checker
{
  const Mesh* mesh;
  std::multiset<halfedge_descriptor> ports; // of the input, at singular vertices
  std::set<vertex_descriptor> singular;
  long twice_p_minus_x_minus_half_b; // 2P - 2X - B of the input
  double last_energy;
  std::size_t cycles = 0;
  std::set<vertex_descriptor> free_ends_seen; // every regular boundary vertex where some cycle ended a separatrix

  Cycle_checker(const Mesh& m, const Graph& g, double energy) : mesh(&m), last_energy(energy)
  {
    std::size_t b = 0;
    for(const auto& s : g.separatrices()) {
      if(s.on_boundary) continue;
      for(halfedge_descriptor h : {s.halfedges.front(), m.opposite(s.halfedges.back())}) {
        if(free_end(h))
          ++b;
        else
          ports.insert(h);
      }
    }
    for(auto v : m.vertices())
      if(g.is_singular(v)) singular.insert(v);
    twice_p_minus_x_minus_half_b = 2 * long(g.number_of_patches()) - 2 * long(g.number_of_crossings()) - long(b);
  }

  bool free_end(halfedge_descriptor h) const
  {
    const vertex_descriptor v = mesh->source(h);
    return mesh->is_border(v) && mesh->degree(v) == 3;
  }

  void operator()(const std::vector<Chain>& chains, const QD::Cycle_report& report)
  {
    ++cycles;
    SCOPED_TRACE("after cycle " + std::to_string(report.cycle));
    EXPECT_LT(report.energy, last_energy);
    last_energy = report.energy;
    EXPECT_EQ(check_rules(*mesh, chains), 0u);
    std::multiset<halfedge_descriptor> used;
    std::set<vertex_descriptor> ends, boundary_nodes;
    std::size_t b = 0;
    for(const Chain& c : chains) {
      const bool on_boundary = std::all_of(c.begin(), c.end(), [&](halfedge_descriptor h) { return mesh->is_border(mesh->edge(h)); });
      for(halfedge_descriptor h : {c.front(), mesh->opposite(c.back())}) {
        if(on_boundary) {
          boundary_nodes.insert(mesh->source(h));
        } else if(free_end(h)) {
          ++b;
          EXPECT_TRUE(ends.insert(mesh->source(h)).second); // one end per boundary vertex
          free_ends_seen.insert(mesh->source(h));
        } else {
          used.insert(h);
        }
      }
      if(on_boundary) { // it ends at the first boundary node: none inside it
        for(std::size_t i = 0; i + 1 < c.size(); ++i) {
          EXPECT_FALSE(singular.count(mesh->target(c[i])));
          EXPECT_FALSE(ends.count(mesh->target(c[i])));
        }
      }
    }
    EXPECT_TRUE(used == ports);
    for(vertex_descriptor v : ends) EXPECT_TRUE(boundary_nodes.count(v)); // the boundary is split there
    const Graph g(*mesh, chains);
    EXPECT_EQ(2 * long(g.number_of_patches()) - 2 * long(g.number_of_crossings()) - long(b), twice_p_minus_x_minus_half_b);
    std::set<vertex_descriptor> s;
    for(std::size_t n = 0; n < g.number_of_nodes(); ++n)
      if(g.node(n).kind == QD::Node_kind::singular) s.insert(g.node(n).vertex);
    EXPECT_TRUE(s == singular);
    EXPECT_EQ(check_graph(*mesh, g, false), g.number_of_patches());
    if(g.number_of_boundary_loops() == 0) {
      EXPECT_EQ(long(g.number_of_patches()), long(g.number_of_crossings()) + g.patch_floor());
    }
    EXPECT_EQ(g.number_of_crossings(), report.crossings);
    EXPECT_EQ(g.number_of_patches(), report.patches);
  }
};

// Simplifies `g` with `np`, checking every cycle.
template <class NamedParameters>
QD::Simplification_statistics simplify_checked(const Mesh& m, Graph& g, const NamedParameters& np,
                                               std::set<vertex_descriptor>* free_ends_seen = nullptr)
{
  Cycle_checker checker(m, g, QD::measure_separatrix_graph(g, np).energy(5));
  const std::size_t before = g.number_of_patches();
  const bool all_rectangles = g.number_of_rectangular_patches() == before;
  std::function<void(const std::vector<Chain>&, const QD::Cycle_report&)> visit = std::ref(checker);
  const QD::Simplification_statistics st = QD::simplify_separatrix_graph(g, np.cycle_visitor(visit));
  EXPECT_EQ(checker.cycles, st.cycles);
  EXPECT_LE(g.number_of_patches(), before);
  EXPECT_EQ(check_graph(m, g, false), g.number_of_rectangular_patches());
  if(all_rectangles) {
    EXPECT_EQ(g.number_of_rectangular_patches(), g.number_of_patches());
  }
  EXPECT_LE(st.energy_after, st.energy_before + 1e-6);
  EXPECT_NEAR(st.energy_after, QD::measure_separatrix_graph(g, np).energy(5), 1e-6);
  if(free_ends_seen != nullptr) *free_ends_seen = checker.free_ends_seen;
  return st;
}

QD::Simplification_statistics simplify_checked(const Mesh& m, Graph& g)
{
  return simplify_checked(m, g, QD::parameters::drift_weight(5.0));
}

TEST(Simplify, TwistedCubesReachTheFloor)
{
  // The paper's Fig. 4: the entangled graph of a twisted cube simplifies to its 6 faces.
  for(auto nk : std::vector<std::pair<std::size_t, std::size_t>>{{8, 1}, {16, 3}, {8, 3}}) {
    SCOPED_TRACE("N = " + std::to_string(nk.first) + ", K = " + std::to_string(nk.second));
    Mesh m;
    QD::make_twisted_cube(nk.first, nk.second, m);
    Graph g = QD::extract_separatrix_graph(m);
    ASSERT_GT(g.number_of_crossings(), 0u);
    const auto st = simplify_checked(m, g);
    EXPECT_EQ(g.number_of_patches(), 6u);
    EXPECT_EQ(g.number_of_crossings(), 0u);
    EXPECT_GT(st.cycles, 0u);
    EXPECT_GT(st.drift_after, 0.0); // the new separatrices drift: the field gave way
    EXPECT_FALSE(st.budget_exhausted);
  }
}

TEST(Simplify, HelicalTorus)
{
  Mesh m;
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m);
  Graph g = QD::extract_separatrix_graph(m);
  const std::size_t before = g.number_of_patches();
  simplify_checked(m, g);
  EXPECT_LT(g.number_of_patches(), before);
  EXPECT_GE(long(g.number_of_patches()), g.patch_floor());
}

TEST(Simplify, NothingToDoOnCleanLayouts)
{
  Mesh m;
  QD::make_twisted_cube(6, 0, m);
  Graph g = QD::extract_separatrix_graph(m);
  const auto st = simplify_checked(m, g);
  EXPECT_EQ(st.cycles, 0u);
  EXPECT_EQ(g.number_of_patches(), 6u);
}

TEST(Simplify, ATorusWithoutSingularitiesEndsAsOneRectangle)
{
  // No singularity: the anchor's grid loops wind round the helical torus and cross themselves
  // 7 times; simplified, one rectangle is left, the floor S - 2 + 2g + anchors = 1.
  Mesh m;
  QD::make_helical_torus(10, 8, 3, {}, m);
  Graph t = QD::extract_separatrix_graph(m);
  EXPECT_EQ(t.number_of_crossings(), 7u);
  simplify_checked(m, t);
  EXPECT_EQ(t.number_of_patches(), 1u);
  EXPECT_EQ(t.number_of_rectangular_patches(), 1u);
  EXPECT_EQ(t.number_of_crossings(), 0u);
}

TEST(Simplify, BoundaryStaysAsItIs)
{
  // A 5 x 5 grid with the middle quad removed: 8 rectangles around the hole, nothing to gain.
  Mesh m;
  QD::make_quad_grid(5, 5, {{2, 2}}, m);
  Graph g = QD::extract_separatrix_graph(m);
  std::set<Chain> boundary;
  for(const auto& s : g.separatrices())
    if(s.on_boundary) boundary.insert(s.halfedges);
  simplify_checked(m, g);
  EXPECT_EQ(g.number_of_patches(), 8u);
  for(const auto& s : g.separatrices()) {
    if(s.on_boundary) {
      EXPECT_TRUE(boundary.count(s.halfedges));
    }
  }
}

// Where the separatrices of `g` end free on the boundary: regular boundary vertices.
std::set<vertex_descriptor> free_ends(const Mesh& m, const Graph& g)
{
  std::set<vertex_descriptor> ends;
  for(const auto& s : g.separatrices())
    if(!s.on_boundary)
      for(vertex_descriptor v : {m.source(s.halfedges.front()), m.target(s.halfedges.back())})
        if(m.is_border(v) && m.degree(v) == 3) ends.insert(v);
  return ends;
}

TEST(Simplify, BoundaryEndsSlide)
{
  // A separatrix that ends on the boundary has one port: a cycle may end it elsewhere on the
  // boundary, or reconnect it to a port. Every cycle keeps the invariants (Cycle_checker).
  struct Case
  {
    std::string name;
    Mesh mesh;
    bool slides;      // some cycle ends a separatrix where none ended before
    bool fewer_ends;  // the result has fewer separatrices ending on the boundary
  };
  std::vector<Case> cases;
  cases.push_back({"twisted cube 8/1, one quad removed", Mesh(), false, false});
  QD::make_twisted_cube(8, 1, cases.back().mesh);
  QD::remove_quads({2 * (3 * 8 + 3)}, cases.back().mesh);
  cases.push_back({"helical torus, two holes", Mesh(), false, true});
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, cases.back().mesh);
  ASSERT_TRUE(cut_two_holes(cases.back().mesh));
  cases.push_back({"twisted cube 16/3, two holes", Mesh(), true, true});
  QD::make_twisted_cube(16, 3, cases.back().mesh);
  ASSERT_TRUE(cut_two_holes(cases.back().mesh));
  const std::string dir = shared_quad_dir();
  if(!dir.empty()) {
    cases.push_back({"fertility, two holes", Mesh(), false, true});
    ASSERT_FALSE(QD::read_quad_mesh(dir + "/fertility_quad.off", cases.back().mesh).has_errors());
    ASSERT_TRUE(cut_two_holes(cases.back().mesh));
  }
  for(const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Mesh& m = c.mesh;
    Graph g = QD::extract_separatrix_graph(m);
    const std::set<vertex_descriptor> before = free_ends(m, g);
    const std::size_t patches = g.number_of_patches();
    std::set<vertex_descriptor> seen;
    const QD::Simplification_statistics st = simplify_checked(m, g, QD::parameters::drift_weight(5.0), &seen);
    const std::set<vertex_descriptor> after = free_ends(m, g);
    std::size_t moved = 0;
    for(vertex_descriptor v : seen) moved += before.count(v) ? 0 : 1;
    std::cout << c.name << ": " << patches << " -> " << g.number_of_patches() << " patches in " << st.cycles
              << " cycles; separatrices ending on the boundary " << before.size() << " -> " << after.size() << "; "
              << moved << " boundary vertices where a cycle ended one and none ended before\n";
    EXPECT_LT(g.number_of_patches(), patches);
    if(c.slides) {
      EXPECT_GT(moved, 0u);
    }
    if(c.fewer_ends) {
      EXPECT_LT(after.size(), before.size());
    }
  }
}

TEST(Simplify, BudgetKeepsAConsistentGraph)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  for(std::size_t budget : {1, 7, 60}) {
    Graph g = QD::extract_separatrix_graph(m);
    const auto st = simplify_checked(m, g, QD::parameters::max_moves(budget));
    EXPECT_TRUE(st.budget_exhausted);
    EXPECT_EQ(st.exhausted_budget, QD::Budget::max_moves);
    EXPECT_LE(st.moves, budget);
    EXPECT_EQ(long(g.number_of_patches()), long(g.number_of_crossings()) + g.patch_floor());
  }
  Graph g = QD::extract_separatrix_graph(m);
  const auto st = QD::simplify_separatrix_graph(g, QD::parameters::time_limit(0.0));
  EXPECT_TRUE(st.budget_exhausted);
  EXPECT_EQ(g.number_of_patches(), 408u); // nothing done: the input graph stays
}

// spot_qf1500 (QuadriFlow: separatrices cross at 1411 of its 1469 vertices) has no cycle within
// 200 moves: every search of the first scan was cut by the budget, and the run used to end there
// with the input's 1467 patches. The budget doubles while the first scan finds nothing for want
// of moves; a reference prototype under the same rules reaches 1099 patches. Where the first
// scan closes a cycle (fandisk) the budget never changes, nor does the result.
TEST(Simplify, BudgetDoublesWhileTheFirstScanFindsNothing)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / ".." / "wild" / "spot_qf1500_quad.obj").string(), m).has_errors());
  Graph g = QD::extract_separatrix_graph(m);
  ASSERT_EQ(g.number_of_patches(), 1467u);
  const auto st = simplify_checked(m, g, QD::parameters::drift_weight(5.0));
  std::cout << "spot_qf1500: 1467 -> " << g.number_of_patches() << " patches in " << st.cycles << " cycles, "
            << st.budget_doublings << " doublings of the per-cycle budget\n";
  EXPECT_GE(st.budget_doublings, 1u);
  EXPECT_LE(g.number_of_patches(), 1100u);
  Graph fixed = QD::extract_separatrix_graph(m);
  const auto st_fixed = QD::simplify_separatrix_graph(fixed, QD::parameters::moves_per_cycle(std::size_t(200) << st.budget_doublings));
  EXPECT_EQ(fixed.number_of_patches(), g.number_of_patches()) << "the doubled budget from the start";
  EXPECT_EQ(st_fixed.budget_doublings, 0u);

  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  Graph f = QD::extract_separatrix_graph(m);
  const auto sf = QD::simplify_separatrix_graph(f);
  EXPECT_EQ(sf.budget_doublings, 0u);
  EXPECT_EQ(f.number_of_patches(), 66u);
}

// Slanted crossings (R1'): on QuadriFlow's meshes separatrices cross at nearly every vertex,
// so that a drift step almost always lands on another separatrix's edge. Allowing it, checked
// after every cycle (the independent rule check counts each slanted crossing once, the Euler
// identity holds, every patch is a rectangle), takes them further than R1-R4 alone.
TEST(Simplify, SlantedCrossingsOnFullyCrossedMeshes)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* name : {"homer_qf1500_quad.obj", "spot_qf1500_quad.obj"}) {
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / ".." / "wild" / name).string(), m).has_errors());
    Graph plain = QD::extract_separatrix_graph(m), slanted = QD::extract_separatrix_graph(m);
    const std::size_t before = plain.number_of_patches();
    QD::simplify_separatrix_graph(plain);
    const auto st = simplify_checked(m, slanted, QD::parameters::drift_weight(5.0).slanted_crossings(true));
    std::cout << name << ": " << before << " -> " << plain.number_of_patches() << " patches under R1-R4, "
              << slanted.number_of_patches() << " with slanted crossings (" << slanted.number_of_slanted_crossings()
              << " of them), " << st.cycles << " cycles\n";
    EXPECT_GT(slanted.number_of_slanted_crossings(), 0u);
    EXPECT_LT(slanted.number_of_patches(), plain.number_of_patches());
  }
  // Not fewer everywhere: the greedy search may end elsewhere (fandisk: 66 under R1-R4, 91).
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  Graph g = QD::extract_separatrix_graph(m);
  simplify_checked(m, g, QD::parameters::drift_weight(5.0).slanted_crossings(true));
  EXPECT_GT(g.number_of_slanted_crossings(), 0u);
  EXPECT_LT(g.number_of_patches(), 408u);
}

// The shape guard bounds what the domain's sizing will see: the spread in input edges of every
// side class of the simplified layout, counted again on its Quad_domain (classes from the
// domain's gluing, the edges of the arcs), stays within the bound (the input's own layout: 1);
// it refuses cycles (fandisk keeps more patches than the paper's search leaves) and never
// changes a search it does not stop.
TEST(Simplify, ClassSpreadGuardBoundsTheSizingsClasses)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  auto spread_of = [&](const Graph& g) {
    const QD::Quad_domain d = QD::make_quad_domain(g);
    const std::vector<double> spreads = QD::class_spreads(d, QD::side_edge_counts(d, g));
    return *std::max_element(spreads.begin(), spreads.end());
  };
  Graph free = QD::extract_separatrix_graph(m);
  const double input_spread = spread_of(free);
  EXPECT_EQ(input_spread, 1.0) << "the input's grid ties sides of equal numbers of edges";
  const auto st_free = QD::simplify_separatrix_graph(free);
  EXPECT_EQ(st_free.spread_rejections, 0u);
  EXPECT_FALSE(std::isfinite(st_free.class_spread_bound));
  const double bound = 8;
  ASSERT_GT(spread_of(free), bound) << "the paper's search must exceed the bound for this test to bite";

  Graph guarded = QD::extract_separatrix_graph(m);
  const auto st = simplify_checked(m, guarded, QD::parameters::max_class_spread(bound));
  EXPECT_DOUBLE_EQ(st.class_spread_bound, (std::max)(bound, input_spread));
  EXPECT_GT(st.spread_rejections, 0u);
  EXPECT_GT(guarded.number_of_patches(), free.number_of_patches());
  EXPECT_LT(guarded.number_of_patches(), 408u);
  EXPECT_LE(spread_of(guarded), st.class_spread_bound * (1 + 1e-6));
  std::cout << "fandisk: spread " << input_spread << " -> " << spread_of(free) << " (" << free.number_of_patches()
            << " patches) unguarded, " << spread_of(guarded) << " (" << guarded.number_of_patches() << " patches, "
            << st.spread_rejections << " cycles refused) within " << st.class_spread_bound << "\n";

  Graph loose = QD::extract_separatrix_graph(m);
  const auto st_loose = QD::simplify_separatrix_graph(loose, QD::parameters::max_class_spread(1e12));
  EXPECT_EQ(st_loose.spread_rejections, 0u);
  EXPECT_TRUE(loose.halfedge_chains() == free.halfedge_chains());
}

TEST(Simplify, FreezeKeepsCreaseSeparatrices)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  auto crease = m.add_property_map<Mesh::Edge_index, bool>("e:crease", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30, crease);
  Graph g = QD::extract_separatrix_graph(m, CGAL::parameters::edge_is_constrained_map(crease));
  std::set<Chain> on_crease;
  for(const auto& s : g.separatrices())
    if(s.on_crease) on_crease.insert(s.halfedges);
  ASSERT_GT(on_crease.size(), 0u);
  simplify_checked(m, g, QD::parameters::feature_handling(QD::Feature_handling::freeze).edge_is_constrained_map(crease));
  std::set<Chain> after;
  for(const auto& s : g.separatrices()) after.insert(s.halfedges);
  for(const Chain& c : on_crease) EXPECT_TRUE(after.count(c)) << "a crease separatrix was deleted";
  std::cout << "fandisk, freeze at 30 degrees: " << on_crease.size() << " crease separatrices kept, "
            << g.number_of_patches() << " patches\n";
  EXPECT_LT(g.number_of_patches(), 408u);
}

TEST(Simplify, SameInputSameResult)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/drillhole_quad.off", m).has_errors());
  Graph a = QD::extract_separatrix_graph(m), b = QD::extract_separatrix_graph(m), c = QD::extract_separatrix_graph(m);
  const auto sa = QD::simplify_separatrix_graph(a);
  QD::simplify_separatrix_graph(b);
  // One thread or two: the searches from the two open ports are independent.
  const auto sc = QD::simplify_separatrix_graph(c, QD::parameters::number_of_threads(1u));
  EXPECT_LT(a.number_of_patches(), 216u);
  EXPECT_TRUE(a.halfedge_chains() == b.halfedge_chains());
  EXPECT_TRUE(a.halfedge_chains() == c.halfedge_chains());
  EXPECT_EQ(sa.moves, sc.moves);
  EXPECT_EQ(sa.path_searches, sc.path_searches);
}

// Retrying every failed opening in every scan, and enumerating moves by the plain mesh search,
// are slower variants of the same algorithm: they too give consistent graphs (checked after
// every cycle) with fewer patches.
TEST(Simplify, SlowerVariants)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  Mesh m;
  ASSERT_FALSE(QD::read_quad_mesh(dir + "/fandisk_quad.off", m).has_errors());
  for(int variant = 0; variant < 2; ++variant) {
    SCOPED_TRACE(variant == 0 ? "retry all" : "mesh search");
    Graph g = QD::extract_separatrix_graph(m);
    const auto st = variant == 0 ? simplify_checked(m, g, QD::parameters::retry_unchanged_openings(true))
                                 : simplify_checked(m, g, QD::parameters::candidate_enumeration(QD::Candidate_enumeration::mesh_search));
    EXPECT_GT(st.cycles, 0u);
    EXPECT_LE(g.number_of_patches(), 88u);
    if(variant == 0) {
      EXPECT_EQ(st.openings_not_retried, 0u);
    }
  }
}

// Every shared mesh: invariants after every cycle, never more patches, and the paper's results
// on its own two inputs (fertility: 253 patches, fandisk: 88).
TEST(Simplify, SharedMeshes)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  const std::map<std::string, std::size_t> paper = {{"fertility_quad.off", 253}, {"fandisk_quad.off", 88}};
  for(const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    SCOPED_TRACE(name);
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(entry.path().string(), m).has_errors());
    Graph g = QD::extract_separatrix_graph(m);
    const std::size_t before = g.number_of_patches(), crossings = g.number_of_crossings();
    const auto st = simplify_checked(m, g);
    std::cout << name << ": X " << crossings << " -> " << g.number_of_crossings() << ", P " << before << " -> "
              << g.number_of_patches() << " (floor " << g.patch_floor() << "), drift " << st.drift_after << ", "
              << st.cycles << " cycles, " << st.seconds << " s\n";
    if(paper.count(name)) {
      EXPECT_LE(g.number_of_patches(), paper.at(name));
    }
  }
}

TEST(Tool, SimplifyWritesItsOutputsIdentically)
{
  const auto dir = fresh_dir("simplify");
  const std::string in = (dir / "cube.off").string();
  ASSERT_EQ(run_tool("generate twisted-cube --size 8 --twist 1 -o '" + in + "'").exit_code, 0);
  std::string first[4];
  for(int run = 0; run < 2; ++run) {
    const auto out = dir / ("run" + std::to_string(run));
    // The second run on one thread: the same outputs.
    const auto r = run_tool("simplify '" + in + "' -o '" + out.string() + "' --quiet" + (run == 1 ? " --threads 1" : ""));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(r.err.empty()) << r.err;
    const std::string files[4] = {"separatrices_before.obj", "separatrices_after.obj", "patches.ply", "summary.json"};
    for(int i = 0; i < 4; ++i) {
      std::string text = slurp(out / files[i]);
      ASSERT_FALSE(text.empty()) << files[i];
      if(i == 3) text = text.substr(0, text.find("\"seconds\"")); // timings differ between runs
      if(run == 0) {
        first[i] = text;
      } else {
        EXPECT_EQ(first[i], text) << files[i] << " differs between runs";
      }
    }
  }
  const std::string summary = slurp(dir / "run0" / "summary.json");
  for(const char* kv : {"\"singular_nodes\": 8", "\"genus\": 0", "\"floor\": 6", "\"cycles\": ", "\"moves\": ",
                        "\"rollbacks\": ", "\"budget_exhausted\": false", "\"exhausted_budget\": null",
                        "\"before\": {\"separatrices\": 12, \"crossings\": 154, \"patches\": 160",
                        "\"after\": {\"separatrices\": 12, \"crossings\": 0, \"patches\": 6"})
    EXPECT_NE(summary.find(kv), std::string::npos) << kv;
  // The after OBJ has the input's vertices and one polyline per separatrix.
  const std::string after = first[1];
  EXPECT_EQ(std::count(after.begin(), after.end(), 'l'), 12);
}

TEST(Tool, SimplifyRejectsBadOptions)
{
  const auto dir = fresh_dir("simplify_bad");
  const std::string in = (dir / "cube.off").string();
  ASSERT_EQ(run_tool("generate twisted-cube --size 4 -o '" + in + "'").exit_code, 0);
  for(const std::string opts : {"--k -1", "--k abc", "--features melt", "--crease-angle 200", "--max-moves x",
                                "--opening-scan sideways", "--time-limit nan", "--threads 3", "--threads 0"}) {
    const auto out = dir / "out";
    const auto r = run_tool("simplify '" + in + "' -o '" + out.string() + "' " + opts);
    EXPECT_EQ(r.exit_code, 2) << opts;
    EXPECT_FALSE(std::filesystem::exists(out)) << opts << ": nothing may be written on failure";
  }
}

} // namespace
