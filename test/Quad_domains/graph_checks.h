// Independent re-derivations of what a separatrix graph must satisfy, from the mesh and the
// separatrix chains alone: ports, R1-R4, patches, rectangles, the rotation system and the
// faces of the graph. Shared by the test suites.
#ifndef QUAD_DOMAINS_GRAPH_CHECKS_H
#define QUAD_DOMAINS_GRAPH_CHECKS_H

#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Quad_domains/Separatrix_graph.h>
#include <CGAL/Quad_domains/generate_quad_meshes.h>

#include <boost/graph/planar_face_traversal.hpp>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace quad_domains_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Mesh::Vertex_index vertex_descriptor;
typedef CGAL::Quad_domains::Separatrix_graph<Mesh> Graph;

// The faces around the first interior vertex from `start` on whose ring is all interior,
// regular and away from the vertices in `taken` (which it joins).
inline std::vector<std::size_t> regular_ring(const Mesh& m, std::size_t start, std::set<std::size_t>& taken)
{
  for(std::size_t i = start; i < m.number_of_vertices(); ++i) {
    const Mesh::Vertex_index v(static_cast<Mesh::size_type>(i));
    if(CGAL::is_border(v, m) || m.degree(v) != 4) continue;
    std::vector<std::size_t> faces;
    std::set<std::size_t> ring;
    bool fine = true;
    for(auto f : CGAL::faces_around_target(m.halfedge(v), m)) {
      faces.push_back(std::size_t(f));
      for(auto w : CGAL::vertices_around_face(m.halfedge(f), m)) {
        fine = fine && !CGAL::is_border(w, m) && m.degree(w) == 4 && !taken.count(std::size_t(w));
        for(auto x : CGAL::vertices_around_target(m.halfedge(w), m)) fine = fine && !taken.count(std::size_t(x));
        ring.insert(std::size_t(w));
      }
    }
    if(!fine) continue;
    taken.insert(ring.begin(), ring.end());
    return faces;
  }
  return {};
}

// Cuts `m` open by two holes: the rings of faces around two regular vertices, a third and
// two thirds of the way through the vertices. False when no such rings are found.
inline bool cut_two_holes(Mesh& m)
{
  std::set<std::size_t> taken;
  std::vector<std::size_t> cut = regular_ring(m, m.number_of_vertices() / 3, taken);
  const std::vector<std::size_t> second = regular_ring(m, 2 * m.number_of_vertices() / 3, taken);
  if(cut.size() != 4 || second.size() != 4) return false;
  cut.insert(cut.end(), second.begin(), second.end());
  CGAL::Quad_domains::remove_quads(cut, m);
  return true;
}

// Removes from `m` the strip of quads through face `start`, across the edge of its first
// halfedge and on across opposite edges until the strip closes: `m` cut along a loop. False
// when the strip runs into the boundary.
inline bool remove_quad_strip(Mesh& m, std::size_t start)
{
  const Mesh::Face_index first(static_cast<Mesh::size_type>(start));
  std::set<std::size_t> strip;
  Mesh::Halfedge_index h = m.halfedge(first);
  do {
    strip.insert(std::size_t(m.face(h)));
    h = m.opposite(m.next(m.next(h)));
    if(m.is_border(h)) return false;
  } while(m.face(h) != first);
  CGAL::Quad_domains::remove_quads(std::vector<std::size_t>(strip.begin(), strip.end()), m);
  return true;
}

// Calls f(name, mesh) on the generated meshes the suites share: the paper's twisted cubes 8/1
// and 16/3 and a helical torus with two collapses.
template <class F>
void for_each_generated_mesh(const F& f)
{
  Mesh m;
  CGAL::Quad_domains::make_twisted_cube(8, 1, m);
  f("twisted cube 8/1", m);
  CGAL::Quad_domains::make_twisted_cube(16, 3, m);
  f("twisted cube 16/3", m);
  CGAL::Quad_domains::make_helical_torus(24, 16, 5, {{3, 3}, {15, 10}}, m);
  f("helical torus", m);
}

// ---------------------------------------------------------------------------------------------
// Independent re-derivations from the separatrix chains alone.

// Faces grouped across edges that no separatrix uses.
std::vector<std::size_t> patches_from_chains(const Mesh& mesh, const Graph& g, std::size_t& count)
{
  std::vector<char> on_sep(mesh.number_of_edges(), 0);
  for(const auto& s : g.separatrices())
    for(auto h : s.halfedges) on_sep[mesh.edge(h)] = 1;
  std::vector<std::size_t> label(mesh.number_of_faces(), std::size_t(-1));
  count = 0;
  for(auto f : mesh.faces()) {
    if(label[f] != std::size_t(-1)) continue;
    std::vector<Mesh::Face_index> stack{f};
    label[f] = count;
    while(!stack.empty()) {
      auto x = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(mesh.halfedge(x), mesh)) {
        auto o = mesh.opposite(h);
        if(on_sep[mesh.edge(h)] || mesh.is_border(o)) continue;
        if(label[mesh.face(o)] == std::size_t(-1)) {
          label[mesh.face(o)] = count;
          stack.push_back(mesh.face(o));
        }
      }
    }
    ++count;
  }
  return label;
}

struct Patch_shape
{
  std::size_t node_corners = 0; // wedges of one face at nodes: the patch's corners
  std::size_t node_other = 0;   // wedges of more faces at nodes (never in a valid layout)
  std::size_t convex = 0;       // one-face wedges elsewhere: the turns of staircases...
  std::size_t concave = 0;      // ...and their three-face partners, which cancel them
  std::size_t other = 0;        // wedges of four or more faces away from nodes
  std::size_t irregular_inside = 0;
  long chi = 0;                 // V - E + F of the patch cut open along separatrices
  bool is_rectangle() const
  {
    return chi == 1 && node_corners == 4 && node_other == 0 && convex == concave && other == 0 && irregular_inside == 0;
  }
};

// Nodes from the chains alone: singular vertices, vertices passed twice, chain ends.
std::vector<char> nodes_from_chains(const Mesh& mesh, const std::vector<std::vector<halfedge_descriptor>>& chains)
{
  std::vector<int> passes(mesh.number_of_vertices(), 0);
  std::vector<char> node(mesh.number_of_vertices(), 0);
  for(const auto& c : chains) {
    node[mesh.source(c.front())] = node[mesh.target(c.back())] = 1;
    for(std::size_t i = 0; i + 1 < c.size(); ++i) ++passes[mesh.target(c[i])];
  }
  for(auto v : mesh.vertices()) {
    std::size_t valence = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh)) { (void)h; ++valence; }
    if(passes[v] >= 2 || (mesh.is_border(v) ? valence != 3 : valence != 4)) node[v] = 1;
  }
  return node;
}

// Shape of every patch from the mesh: wedges around each vertex between separatrix edges.
std::vector<Patch_shape> shapes_from_chains(const Mesh& mesh, const Graph& g, const std::vector<std::size_t>& label,
                                            std::size_t count)
{
  std::vector<int> uses(mesh.number_of_edges(), 0);
  for(const auto& s : g.separatrices())
    for(auto h : s.halfedges) ++uses[mesh.edge(h)];
  std::vector<char> on_sep(mesh.number_of_edges(), 0), slant_end(mesh.number_of_vertices(), 0);
  for(auto e : mesh.edges()) {
    on_sep[e] = uses[e] > 0;
    // An edge of two separatrices (R1', checked by check_rules()): at its ends the patches
    // turn a corner (a wedge of one face) or go on straight (two faces).
    if(uses[e] == 2) slant_end[mesh.vertex(e, 0)] = slant_end[mesh.vertex(e, 1)] = 1;
  }
  const std::vector<char> node = nodes_from_chains(mesh, g.halfedge_chains());
  auto cut = [&](halfedge_descriptor h) { return on_sep[mesh.edge(h)] || mesh.is_border(mesh.edge(h)); };
  std::vector<Patch_shape> shape(count);
  std::vector<long> faces(count, 0), twice_edges(count, 0);
  for(auto f : mesh.faces()) ++faces[label[f]];
  for(auto h : mesh.halfedges())
    if(!mesh.is_border(h)) twice_edges[label[mesh.face(h)]] += cut(h) ? 2 : 1;
  for(auto v : mesh.vertices()) {
    std::size_t valence = 0, cuts = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh)) {
      ++valence;
      cuts += cut(h) ? 1 : 0;
    }
    const bool irregular = mesh.is_border(v) ? valence != 3 : valence != 4;
    if(cuts == 0) {
      auto& s = shape[label[mesh.face(mesh.halfedge(v))]];
      ++s.chi;
      s.irregular_inside += irregular ? 1 : 0;
      continue;
    }
    // Each wedge starts at a face corner whose incoming halfedge runs along a cut edge; walk
    // counter-clockwise (to the next face around v) until the next cut.
    for(auto h : CGAL::halfedges_around_target(v, mesh)) {
      if(mesh.is_border(h) || !cut(h)) continue;
      std::size_t n = 0;
      halfedge_descriptor c = h;
      do {
        ++n;
        c = mesh.opposite(mesh.next(c));
      } while(!mesh.is_border(c) && !cut(c));
      auto& s = shape[label[mesh.face(h)]];
      ++s.chi;
      if(slant_end[v] && n == 2) continue;
      if(node[v]) (n == 1 ? s.node_corners : s.node_other) += 1;
      else if(n == 1) ++s.convex;
      else if(n == 3) ++s.concave;
      else if(n > 3) ++s.other;
    }
  }
  for(std::size_t p = 0; p < count; ++p) shape[p].chi += faces[p] - twice_edges[p] / 2;
  return shape;
}

// How many separatrices use each edge.
std::vector<int> edge_uses(const Mesh& mesh, const Graph& g)
{
  std::vector<int> uses(mesh.number_of_edges(), 0);
  for(const auto& s : g.separatrices())
    for(auto h : s.halfedges) ++uses[mesh.edge(h)];
  return uses;
}

// A halfedge along dart `d` with the patches on its two sides: the first whose edge only one
// separatrix uses (a slanted crossing's edge borders other patches than the arcs along it).
halfedge_descriptor side_halfedge(const Mesh& mesh, const Graph& g, const std::vector<int>& uses, std::size_t d)
{
  const auto& c = g.arc(Graph::arc_of_dart(d)).halfedges;
  for(std::size_t k = 0; k < c.size(); ++k) {
    const auto h = Graph::is_forward_dart(d) ? c[k] : mesh.opposite(c[c.size() - 1 - k]);
    if(uses[mesh.edge(h)] == 1) return h;
  }
  ADD_FAILURE() << "dart " << d << " runs along shared edges only";
  return g.dart_halfedge(d);
}

// R1-R4 and R1' of DESIGN.md section 2 on the chains alone; returns the number of violations
// found (each also reported as a test failure, if `report`).
std::size_t check_rules(const Mesh& mesh, const std::vector<std::vector<halfedge_descriptor>>& chains, bool report = true)
{
  std::size_t bad = 0;
  auto fail = [&bad, report](const std::string& what) {
    if(report) ADD_FAILURE() << what;
    ++bad;
  };
  auto irregular = [&mesh](vertex_descriptor v) {
    std::size_t valence = 0;
    for(auto h : CGAL::halfedges_around_target(v, mesh)) { (void)h; ++valence; }
    return mesh.is_border(v) ? valence != 3 : valence != 4;
  };
  auto straight = [&mesh](halfedge_descriptor h) { return mesh.next(mesh.opposite(mesh.next(h))); };
  auto left = [&mesh](halfedge_descriptor h) { return mesh.next(h); };
  auto right = [&mesh](halfedge_descriptor h) { return mesh.opposite(mesh.prev(mesh.opposite(h))); };
  // Without any singular vertex, separatrices start and end at one anchor vertex.
  bool plain = true;
  for(auto v : mesh.vertices()) plain = plain && !irregular(v);
  std::set<vertex_descriptor> anchors;
  std::vector<int> edge_use(mesh.number_of_edges(), 0);
  // Per edge, the separatrix whose transverse step it is (the first turn of each pair turns onto it).
  std::vector<long> transverse_of(mesh.number_of_edges(), -1);
  std::vector<std::vector<std::pair<std::size_t, bool>>> passages(mesh.number_of_vertices());
  for(std::size_t s = 0; s < chains.size(); ++s) {
    const auto& c = chains[s];
    const std::string name = "separatrix " + std::to_string(s);
    for(auto h : c) ++edge_use[mesh.edge(h)];
    auto end_ok = [&](vertex_descriptor v) {
      if(irregular(v) || mesh.is_border(v)) return true;
      anchors.insert(v);
      return plain;
    };
    if(!end_ok(mesh.source(c.front())) || !end_ok(mesh.target(c.back())))
      fail(name + " does not run from port to port (or to the boundary)");
    bool on_boundary = true;
    for(auto h : c) on_boundary = on_boundary && mesh.is_border(mesh.edge(h));
    if(on_boundary) continue; // the boundary as it is: no rule on its steps
    bool transverse = false;
    int side = 0; // +1 left, -1 right
    for(std::size_t i = 1; i < c.size(); ++i) {
      const auto w = mesh.target(c[i - 1]);
      if(irregular(w)) fail(name + " passes through a singular vertex (R2)");
      const bool go_straight = c[i] == straight(c[i - 1]);
      passages[w].emplace_back(s, go_straight);
      if(go_straight) {
        if(transverse) fail(name + ": two transverse steps in a row (R4)");
        continue;
      }
      const int turn = c[i] == left(c[i - 1]) ? 1 : c[i] == right(c[i - 1]) ? -1 : 0;
      if(turn == 0) fail(name + " turns back on itself");
      if(!transverse) {
        if(side != 0 && turn != side) fail(name + ": drift changes side (R4)");
        side = turn;
        transverse_of[mesh.edge(c[i])] = long(s);
      } else if(turn != -side) {
        fail(name + ": the step after a transverse one does not turn back (R4)");
      }
      transverse = !transverse;
    }
    if(transverse) fail(name + " ends with a transverse step (R4)");
  }
  if(anchors.size() > 1) fail("separatrices end at " + std::to_string(anchors.size()) + " anchors");
  // R1': an edge used twice is the transverse step of one separatrix and a straight step of the
  // other, whose passages are the only ones at both of its ends: one straight, one turning.
  std::vector<char> slant_end(mesh.number_of_vertices(), 0);
  for(auto e : mesh.edges()) {
    if(edge_use[e] < 2) continue;
    const std::string edge_name = "edge " + std::to_string(std::size_t(e));
    if(edge_use[e] > 2 || transverse_of[e] < 0) {
      fail(edge_name + " is used twice (R1) and is no slanted crossing (R1')");
      continue;
    }
    for(auto v : {mesh.vertex(e, 0), mesh.vertex(e, 1)}) {
      const auto& p = passages[v];
      const bool one_each = p.size() == 2 && p[0].first != p[1].first && p[0].second != p[1].second &&
                            long(p[p[0].second ? 1 : 0].first) == transverse_of[e];
      if(!one_each) fail(edge_name + ": an end of a slanted crossing has other passages than one straight and its turn (R1')");
      slant_end[v] = 1;
    }
  }
  for(auto v : mesh.vertices()) {
    const auto& p = passages[v];
    if(p.size() > 2) fail("vertex " + std::to_string(std::size_t(v)) + " has more than two passages (R3)");
    if(p.size() == 2 && (!p[0].second || !p[1].second) && !slant_end[v])
      fail("vertex " + std::to_string(std::size_t(v)) + " is shared by a turning passage (R3)");
  }
  return bad;
}

// Checks everything that must hold for any graph; returns the number of rectangles re-derived
// from the mesh. `traced` graphs (fresh from extraction) also go straight everywhere.
std::size_t check_graph(const Mesh& mesh, const Graph& g, bool traced = true)
{
  EXPECT_EQ(check_rules(mesh, g.halfedge_chains()), 0u);
  // Ports: every outgoing halfedge of every singular vertex starts or ends exactly one separatrix.
  std::map<halfedge_descriptor, int> port_use;
  for(const auto& s : g.separatrices()) {
    ++port_use[s.halfedges.front()];
    ++port_use[mesh.opposite(s.halfedges.back())];
  }
  for(auto v : mesh.vertices()) {
    if(!g.is_singular(v)) continue;
    EXPECT_NE(g.node_of_vertex(v), Graph::none);
    for(auto h : CGAL::halfedges_around_source(v, mesh)) EXPECT_EQ(port_use[h], 1) << "port of vertex " << v;
  }

  // Separatrices walk straight (opposite halfedges) through regular interior vertices.
  for(const auto& s : g.separatrices())
    for(std::size_t i = 0; i + 1 < s.halfedges.size(); ++i) {
      const auto w = mesh.target(s.halfedges[i]);
      EXPECT_FALSE(g.is_singular(w));
      if(traced && !mesh.is_border(w)) {
        EXPECT_EQ(s.halfedges[i + 1], mesh.next(mesh.opposite(mesh.next(s.halfedges[i]))));
      }
    }

  // Rotation system: consecutive darts around a node are met in this order when turning
  // counter-clockwise, and no other port of the node lies between them; checked by turning
  // clockwise (next(opposite(h))) from each dart back to its predecessor.
  for(std::size_t n = 0; n < g.number_of_nodes(); ++n) {
    const auto& rot = g.rotation(n);
    EXPECT_EQ(rot.size(), degree(Graph::node_descriptor(n), g.graph()));
    for(std::size_t i = 0; i < rot.size(); ++i) {
      EXPECT_EQ(g.dart_origin(rot[i]), n);
      const std::size_t before = rot[(i + rot.size() - 1) % rot.size()];
      const auto prev = g.dart_halfedge(before);
      auto h = g.dart_halfedge(rot[i]);
      if(h == prev && rot.size() > 1) {
        // Two darts along a slanted crossing's edge: counter-clockwise, the straight one first
        // when the other turns left at the edge's far end.
        const auto second = [&](std::size_t d) {
          const auto& c = g.arc(Graph::arc_of_dart(d)).halfedges;
          return Graph::is_forward_dart(d) ? c[1] : mesh.opposite(c[c.size() - 2]);
        };
        const auto straight = mesh.next(mesh.opposite(mesh.next(h)));
        const auto turning = second(rot[i]) == straight ? second(before) : second(rot[i]);
        EXPECT_EQ(second(rot[i]) == straight ? 1 : 0, turning == mesh.next(h) ? 0 : 1) << "node " << n;
        continue;
      }
      do {
        h = mesh.next(mesh.opposite(h));
      } while(g.dart_of_halfedge(h) == Graph::none);
      EXPECT_EQ(h, prev) << "node " << n;
    }
  }

  // Patches: the graph's labels are a relabelling of the ones re-derived here.
  std::size_t count = 0;
  const std::vector<std::size_t> label = patches_from_chains(mesh, g, count);
  EXPECT_EQ(count, g.number_of_patches());
  std::map<std::size_t, std::size_t> relabel;
  for(auto f : mesh.faces()) {
    auto it = relabel.emplace(label[f], g.patch_of_face(f)).first;
    EXPECT_EQ(it->second, g.patch_of_face(f));
  }
  EXPECT_EQ(relabel.size(), count);

  // Rectangles re-derived: a disk, four quarter-turn corners, no other turn, regular inside.
  std::size_t rectangles = 0;
  const std::vector<Patch_shape> shape = shapes_from_chains(mesh, g, label, count);
  for(std::size_t p = 0; p < count; ++p) {
    const bool rectangle = shape[p].is_rectangle();
    rectangles += rectangle ? 1 : 0;
    EXPECT_EQ(rectangle, g.patch(relabel[p]).is_rectangle()) << "patch " << p;
  }
  EXPECT_EQ(rectangles, g.number_of_rectangular_patches());

  // Faces of the graph (our dart traversal) against the patches on the mesh: each dart loop
  // runs along arcs whose left side lies in the patch of that loop.
  const std::vector<int> uses = edge_uses(mesh, g);
  for(std::size_t p = 0; p < g.number_of_patches(); ++p)
    for(const auto& loop : g.patch(p).boundary)
      for(std::size_t d : loop) EXPECT_EQ(g.patch_of_face(mesh.face(side_halfedge(mesh, g, uses, d))), p);
  for(std::size_t d = 0; d < g.number_of_darts(); ++d) {
    const auto h = side_halfedge(mesh, g, uses, d);
    EXPECT_EQ(g.dart_left_patch(d), mesh.is_border(h) ? Graph::none : g.patch_of_face(mesh.face(h))) << "dart " << d;
  }
  return rectangles;
}

// Boost's face traversal over the rotation system: every face found is the boundary of one
// patch, with the same arcs (an arc with the patch on both sides counted twice).
struct Collect_faces : boost::planar_face_traversal_visitor
{
  std::vector<std::vector<std::size_t>> faces;
  const Graph* g = nullptr;
  void begin_face() { faces.emplace_back(); }
  template <class Edge>
  void next_edge(Edge e) { faces.back().push_back(g->graph()[e].index); }
};

void check_face_traversal(const Mesh& mesh, const Graph& g)
{
  for(std::size_t a = 0; a < g.number_of_arcs(); ++a)
    ASSERT_NE(g.arc(a).source_node, g.arc(a).target_node) << "boost's traversal needs a graph without self-loops";
  Collect_faces visitor;
  visitor.g = &g;
  boost::planar_face_traversal(g.graph(), g.planar_embedding(), visitor, g.arc_index_map());

  // Patch -> sorted arcs around it, from the mesh: each arc's halfedge side faces. The outside
  // of each boundary loop is a face of the graph too (keyed after the patches).
  std::map<halfedge_descriptor, std::size_t> border_loop;
  std::size_t loops = 0;
  for(auto h : mesh.halfedges()) {
    if(!mesh.is_border(h) || border_loop.count(h)) continue;
    const std::size_t id = g.number_of_patches() + loops++;
    for(auto c : CGAL::halfedges_around_face(h, mesh)) border_loop[c] = id;
  }
  std::map<std::size_t, std::vector<std::size_t>> patch_arcs;
  const std::vector<int> uses = edge_uses(mesh, g);
  for(std::size_t a = 0; a < g.number_of_arcs(); ++a) {
    const auto h = side_halfedge(mesh, g, uses, 2 * a);
    for(auto side : {h, mesh.opposite(h)})
      patch_arcs[mesh.is_border(side) ? border_loop[side] : g.patch_of_face(mesh.face(side))].push_back(a);
  }

  std::multiset<std::vector<std::size_t>> from_mesh, from_boost;
  for(auto& kv : patch_arcs) {
    std::sort(kv.second.begin(), kv.second.end());
    from_mesh.insert(kv.second);
  }
  for(auto& f : visitor.faces) {
    std::sort(f.begin(), f.end());
    from_boost.insert(f);
  }
  EXPECT_EQ(visitor.faces.size(), g.number_of_patches() + loops);
  EXPECT_EQ(loops, g.number_of_boundary_loops());
  EXPECT_TRUE(from_mesh == from_boost);
}

} // namespace quad_domains_test

#endif
