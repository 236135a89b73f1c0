// The fast enumeration of moves (corridors walked over the rotation system, Sec. 3.5) against
// the plain mesh-level reference: on every mesh of ../shared/data/quad and on those of
// ../shared/data/wild below 10,000 faces, from every open port met at the root
// of a cycle and one and two moves deep, the same closing moves and continuations to the
// singular nodes on the walls, with the same energies; no move the reference does not find.
#include "graph_checks.h"
#include "test_support.h"

#include <CGAL/Quad_domains/extract_separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>
#include <CGAL/Quad_domains/internal/Corridor.h>
#include <CGAL/Quad_domains/internal/Path_search.h>
#include <CGAL/Quad_domains/internal/Staircase_distances.h>
#include <CGAL/Quad_domains/read_quad_mesh.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <queue>
#include <tuple>
#include <utility>

namespace {

using namespace quad_domains_test;
namespace QD = CGAL::Quad_domains;
typedef QD::internal::Separatrix_layout<Mesh> Layout;
typedef QD::internal::Path_search<Mesh> Search;
typedef Search::Candidate Candidate;
typedef Layout::Id Id;

struct Comparison
{
  std::size_t searches = 0, walled = 0, moves = 0, missed = 0, other_energy = 0, extra = 0;
  std::size_t missed_in_corridor = 0, stopped_early = 0, early_missed = 0;
  double reference_seconds = 0, fast_seconds = 0;
  std::size_t beyond_paper = 0; // continuations to a port that is not a node on the walls (allowed)
};

class Comparer
{
public:
  // The reference searches without the staircase bounds (none fit in 0 entries): it prunes by
  // energy alone, so it also checks that the bounds drop no move.
  Comparer(const Mesh& m, Layout& layout, bool slanted)
    : mesh_(m), layout_(layout), no_bounds_(layout, 0), reference_(layout, &no_bounds_), fast_(layout), corridor_(layout)
  {
    reference_.allow_slanted_crossings(slanted);
    fast_.allow_slanted_crossings(slanted);
  }

  // Compares both enumerations from the two open ports, then goes `depth` moves deeper along the
  // reference's best continuations.
  void compare(halfedge_descriptor a, halfedge_descriptor b, double budget, int depth, Comparison& c)
  {
    std::vector<Candidate> reference;
    for(auto [from, other] : {std::make_pair(a, b), std::make_pair(b, a)}) {
      std::vector<Candidate> r, f;
      auto t0 = std::chrono::steady_clock::now();
      reference_.search(from, other, budget, r);
      auto t1 = std::chrono::steady_clock::now();
      c.reference_seconds += std::chrono::duration<double>(t1 - t0).count();
      ++c.searches;
      const bool walled = corridor_.walk(from, other);
      c.walled += walled ? 1 : 0;
      fast_.search(from, other, budget, f, walled ? &corridor_ : nullptr);
      c.fast_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      std::map<std::pair<halfedge_descriptor, Id>, double> found, wanted;
      for(const Candidate& x : f) found[{x.to, x.deleted}] = x.energy;
      const auto& targets = corridor_.target_ports();
      for(const Candidate& x : r) {
        ++c.moves;
        wanted[{x.to, x.deleted}] = x.energy;
        if(walled && x.deleted != Layout::none && std::find(targets.begin(), targets.end(), x.to) == targets.end())
          ++c.beyond_paper;
        const auto it = found.find({x.to, x.deleted});
        if(it == found.end()) {
          ++c.missed;
          if(!walled || x.deleted == Layout::none || std::find(targets.begin(), targets.end(), x.to) != targets.end())
            ++c.missed_in_corridor;
        } else if(std::abs(it->second - x.energy) > 1e-9 * (1 + x.energy))
          ++c.other_energy;

      }
      for(const auto& x : found) c.extra += wanted.count(x.first) ? 0 : 1;
      // Stopped early once it has the closing move and the 3 best continuations: the same
      // closing move, and every continuation that changes the energy less than it guarantees.
      std::vector<Candidate> early;
      fast_.search(from, other, budget, early, walled ? &corridor_ : nullptr, 3);
      const double below = fast_.found_below();
      c.stopped_early += fast_.complete() ? 0 : 1;
      std::map<std::pair<halfedge_descriptor, Id>, double> early_found;
      for(const Candidate& x : early) early_found[{x.to, x.deleted}] = x.energy;
      for(const Candidate& x : f) {
        // (The full search also reports closing moves too dear to be valid.)
        const bool needed = x.deleted == Layout::none ? x.energy < budget : x.energy - layout_.separatrix(x.deleted).energy < below;
        const auto it = early_found.find({x.to, x.deleted});
        if(needed && (it == early_found.end() || std::abs(it->second - x.energy) > 1e-9 * (1 + x.energy))) ++c.early_missed;
      }
      reference.insert(reference.end(), r.begin(), r.end());
    }
    if(depth == 0) return;
    // One step deeper along the best valid continuation, as the search would take it.
    const Candidate* best = nullptr;
    double best_change = 0;
    for(const Candidate& x : reference) {
      if(x.deleted == Layout::none) continue;
      const double change = x.energy - layout_.separatrix(x.deleted).energy;
      if(change < budget && (best == nullptr || change < best_change)) {
        best = &x;
        best_change = change;
      }
    }
    if(best == nullptr) return;
    const halfedge_descriptor other = best->from == a ? b : a;
    const halfedge_descriptor freed =
        layout_.first_port(best->deleted) == best->to ? layout_.last_port(best->deleted) : layout_.first_port(best->deleted);
    const Id deleted = best->deleted;
    const std::size_t count = layout_.number_of_separatrices();
    layout_.kill(deleted);
    const Id created = layout_.add(best->path);
    compare(other, freed, budget - best_change, depth - 1, c);
    layout_.kill(created);
    layout_.truncate(count);
    layout_.revive(deleted);
  }

private:
  const Mesh& mesh_;
  Layout& layout_;
  QD::internal::Staircase_distances<Mesh> no_bounds_;
  Search reference_, fast_;
  QD::internal::Corridor<Mesh> corridor_;
};

Comparison compare_on(const Mesh& m, bool slanted)
{
  const Graph g = QD::extract_separatrix_graph(m);
  const QD::Separatrix_energy<Mesh> energy(m, g.indices(), 5.0, CGAL::parameters::default_values());
  Layout layout(m, g.indices(), energy);
  for(const auto& s : g.separatrices()) layout.add(s.halfedges, s.on_boundary);
  Comparer comparer(m, layout, slanted);
  Comparison c;
  const std::size_t n = layout.number_of_separatrices();
  for(Id s = 0; s < n; ++s) {
    if(layout.separatrix(s).frozen) continue;
    const halfedge_descriptor a = layout.first_port(s), b = layout.last_port(s);
    const double e = layout.separatrix(s).energy;
    layout.kill(s);
    comparer.compare(a, b, e, 2, c);
    layout.revive(s);
  }
  return c;
}

void expect_same_moves(const std::string& name, const Mesh& m, bool slanted = false)
{
  SCOPED_TRACE(name);
  const Comparison c = compare_on(m, slanted);
  std::cout << name << ": " << c.searches << " searches (" << c.walled << " with a walled corridor), " << c.moves
            << " moves of the reference (" << c.beyond_paper << " continuations beyond the paper's wall nodes), "
            << c.missed << " missed (" << c.missed_in_corridor << " to a wall node), " << c.other_energy << " with another energy; " << c.reference_seconds << " s vs " << c.fast_seconds << " s; " << c.stopped_early << " searches stopped early, "
            << c.early_missed << " moves they should have found\n";
  if(QD::extract_separatrix_graph(m).number_of_singular_nodes() > 0) { EXPECT_GT(c.moves, 0u); } // a torus has none
  // Every move of the paper's corridors, and every closing move, with the reference's energy;
  // the reference may also reach ports beyond the corridor (DESIGN.md: an allowed superset).
  EXPECT_EQ(c.missed_in_corridor, 0u);
  EXPECT_LE(c.missed, c.beyond_paper);
  EXPECT_EQ(c.other_energy, 0u);
  EXPECT_EQ(c.extra, 0u);
  EXPECT_EQ(c.early_missed, 0u);
}

TEST(Corridors, SameMovesAsTheMeshSearchOnSharedMeshes)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const auto& file : sorted_files(dir)) {
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(file.string(), m).has_errors());
    if(QD::extract_separatrix_graph(m).number_of_separatrices() == 0) continue;
    expect_same_moves(file.filename().string(), m);
  }
}

// With slanted crossings (R1') allowed in both, on the fully crossed QuadriFlow meshes, where
// nearly every drift step shares an edge: two moves deep, the walls walked over crossings at a
// slant still give every move the reference makes to a wall node.
TEST(Corridors, SameMovesAsTheMeshSearchWithSlantedCrossings)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* name : {"spot_qf1500_quad.obj", "homer_qf1500_quad.obj", "joint_qf1500_quad.obj"}) {
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh((std::filesystem::path(dir) / ".." / "wild" / name).string(), m).has_errors());
    expect_same_moves(std::string(name) + ", slanted crossings", m, true);
  }
}

// The corpus users bring (../shared/data/wild) below 10,000 faces: artist models whose walls
// are short, and QuadriFlow meshes whose separatrices cross almost everywhere.
TEST(Corridors, SameMovesAsTheMeshSearchOnWildMeshes)
{
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const auto& file : sorted_files((std::filesystem::path(dir) / ".." / "wild").string())) {
    if(file.extension() != ".obj" && file.extension() != ".off" && file.extension() != ".ply") continue;
    Mesh m;
    ASSERT_FALSE(QD::read_quad_mesh(file.string(), m).has_errors());
    if(m.number_of_faces() >= 10000 || QD::extract_separatrix_graph(m).number_of_separatrices() == 0) continue;
    expect_same_moves(file.filename().string(), m);
  }
}

TEST(Corridors, SameMovesAsTheMeshSearchOnGeneratedMeshes)
{
  for_each_generated_mesh([](const std::string& name, const Mesh& m) { expect_same_moves(name, m); });
}

// The bounds the search prunes with, against a plain forward Dijkstra over the staircase steps
// on the bare mesh: from a sample of ports, the cheapest staircase into every port it reaches
// costs exactly its first step plus the table's bound at the start, and a port it cannot
// reach has no finite bound there. Also: each step, walked backwards, leads to its state.
void expect_exact_staircase_bounds(const std::string& name, const Mesh& m)
{
  SCOPED_TRACE(name);
  const Graph g = QD::extract_separatrix_graph(m);
  const QD::Separatrix_energy<Mesh> energy(m, g.indices(), 5.0, CGAL::parameters::default_values());
  const Layout layout(m, g.indices(), energy);
  QD::internal::Staircase_distances<Mesh> stairs(layout);
  auto regular = [&](vertex_descriptor v) { return !layout.is_singular(v) && !layout.is_on_border(v); };

  std::size_t steps = 0, inverse_misses = 0;
  for(halfedge_descriptor h : m.halfedges()) {
    if(!regular(m.target(h))) continue;
    for(unsigned t = 0; t < 2; ++t)
      for(unsigned side = t; side < 3; ++side)
        QD::internal::for_each_staircase_step(layout, h, t, side, [&](halfedge_descriptor o, bool, unsigned t2, unsigned s2) {
          ++steps;
          bool back = false;
          QD::internal::for_each_staircase_predecessor(layout, o, t2, s2, [&](halfedge_descriptor p, unsigned t1, unsigned s1) {
            back = back || (p == h && t1 == t && s1 == side);
          });
          inverse_misses += back ? 0 : 1;
        });
  }
  EXPECT_GT(steps, 0u);
  EXPECT_EQ(inverse_misses, 0u);

  std::vector<halfedge_descriptor> ports;
  for(vertex_descriptor v : m.vertices())
    if(layout.is_singular(v))
      for(halfedge_descriptor h : CGAL::halfedges_around_source(v, m)) ports.push_back(h);
  ASSERT_FALSE(ports.empty());
  std::size_t checked = 0, wrong = 0, unreachable_wrong = 0;
  const std::size_t stride = (std::max<std::size_t>)(1, ports.size() / 6);
  for(std::size_t i = 0; i < ports.size(); i += stride) {
    const halfedge_descriptor q = ports[i];
    // Forward, from the port's first step: cheapest cost of each (halfedge, transverse, side).
    typedef std::tuple<double, std::size_t, unsigned, unsigned> Item;
    std::map<std::tuple<std::size_t, unsigned, unsigned>, double> best;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
    std::map<halfedge_descriptor, double> into; // cheapest arrival by each port
    queue.emplace(layout.cost_along(q), std::size_t(q), 0u, 0u);
    while(!queue.empty()) {
      const auto [cost, hi, t, side] = queue.top();
      queue.pop();
      if(!best.emplace(std::make_tuple(hi, t, side), cost).second) continue;
      const halfedge_descriptor h(static_cast<Mesh::size_type>(hi));
      if(layout.is_singular(m.target(h))) {
        if(t == 0 && !into.count(m.opposite(h))) into[m.opposite(h)] = cost;
        continue;
      }
      if(!regular(m.target(h))) continue;
      QD::internal::for_each_staircase_step(layout, h, t, side, [&](halfedge_descriptor o, bool, unsigned t2, unsigned s2) {
        queue.emplace(cost + (t2 ? layout.cost_across(o) : layout.cost_along(o)), std::size_t(o), t2, s2);
      });
    }
    const std::size_t start = QD::internal::staircase_state(g.indices()(q), 0, 0);
    for(halfedge_descriptor p : ports) {
      const auto* table = stairs.into(p, std::numeric_limits<double>::infinity());
      ASSERT_NE(table, nullptr);
      const auto it = into.find(p);
      if(it == into.end()) {
        unreachable_wrong += table[start].load() == std::numeric_limits<float>::max() ? 0 : 1;
        continue;
      }
      ++checked;
      // Sums of steps rounded down to float: exact to float precision, never above.
      const double bound = layout.cost_along(q) + table[start].load();
      if(!(bound <= it->second && bound >= it->second * (1 - 1e-4))) ++wrong;
    }
  }
  std::cout << name << ": " << steps << " steps walked back, " << checked << " bounds checked\n";
  EXPECT_GT(checked, 0u);
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(unreachable_wrong, 0u);
}

TEST(Staircases, BoundsAreTheCheapestBareStaircases)
{
  Mesh m;
  QD::make_twisted_cube(8, 1, m);
  expect_exact_staircase_bounds("twisted cube 8/1", m);
  QD::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m);
  expect_exact_staircase_bounds("helical torus", m);
  QUAD_DOMAINS_REQUIRE_SHARED_DATA(dir);
  for(const char* file : {"fandisk_quad.off", "fertility_quad.off", "bolt_quad.obj"}) {
    Mesh s;
    ASSERT_FALSE(QD::read_quad_mesh(dir + "/" + file, s).has_errors());
    expect_exact_staircase_bounds(file, s);
  }
}

} // namespace
