// Slanted crossings (rule R1' of the manual's simplification section): the one way two
// separatrices may share a mesh edge. The edge is the transverse step of separatrix A (the
// middle edge of one of A's turn pairs, paired from A's start) and a step of separatrix B,
// which goes straight through both of its endpoints; neither endpoint carries any other
// passage. It is the discrete picture of A crossing B at a slant: one crossing.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_SLANTED_CROSSINGS_H
#define CGAL_QUAD_DOMAINS_INTERNAL_SLANTED_CROSSINGS_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>

#include <algorithm>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

// Calls f(i) for the positions i in `chain` whose halfedge is a transverse step: the turns at
// the interior vertices are paired from the start, the first of each pair turning onto
// chain[i], the second turning back. (Pairing matters: in a staircase L R L R the step between
// two pairs also has turns at both ends, but it is a step along the separatrix.)
template <class PolygonMesh, class F>
void for_each_transverse_step(const std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>& chain,
                              const PolygonMesh& mesh, const F& f)
{
  bool open = false;
  for(std::size_t i = 1; i < chain.size(); ++i) {
    if(chain[i] == straight_ahead(chain[i - 1], mesh)) continue;
    if(!open) f(i);
    open = !open;
  }
}

template <class PolygonMesh>
struct Slanted_crossing
{
  typename boost::graph_traits<PolygonMesh>::halfedge_descriptor edge; // the shared edge, as A runs along it
  std::size_t turning = 0;  // A: the separatrix whose transverse step it is
  std::size_t straight = 0; // B: the one that goes straight along it
  std::size_t turning_arc = std::size_t(-1), straight_arc = std::size_t(-1);   // their arcs along it, in a graph
  std::size_t turning_dart = std::size_t(-1), straight_dart = std::size_t(-1); // and the darts leaving along it
};

// The slanted crossings of the halfedge chains `chains` (interior chains: not along the
// boundary), given which chain uses each edge first and second (`first_user`, `second_user`
// per halfedge index, `none` where unused). Returns false with `error` set when an edge is
// shared otherwise than by R1'.
template <class PolygonMesh>
bool find_slanted_crossings(const std::vector<std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>>& chains,
                            const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index,
                            const std::vector<std::size_t>& first_user, const std::vector<std::size_t>& second_user,
                            std::vector<Slanted_crossing<PolygonMesh>>& out, std::string& error)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  const std::size_t none = std::size_t(-1);
  // Passages per vertex: how many, and how many go straight.
  std::vector<unsigned char> passages(index.vertex_bound(), 0), straight(index.vertex_bound(), 0);
  for(const auto& c : chains)
    for(std::size_t i = 0; i + 1 < c.size(); ++i) {
      const std::size_t w = index(target(c[i], mesh));
      ++passages[w];
      straight[w] += c[i + 1] == straight_ahead(c[i], mesh) ? 1 : 0;
    }
  auto goes_straight_through = [&](const std::vector<halfedge_descriptor>& c, halfedge_descriptor h) {
    for(std::size_t i = 0; i < c.size(); ++i) {
      if(c[i] != h && c[i] != opposite(h, mesh)) continue;
      return i > 0 && i + 1 < c.size() && c[i] == straight_ahead(c[i - 1], mesh) && c[i + 1] == straight_ahead(c[i], mesh);
    }
    return false;
  };
  // Per edge (its halfedge of lower index), the chain whose transverse step it is, and that step.
  auto edge_of = [&](halfedge_descriptor h) { return (std::min)(index(h), index(opposite(h, mesh))); };
  std::vector<std::size_t> turning(index.halfedge_bound(), none);
  std::vector<halfedge_descriptor> step(index.halfedge_bound());
  for(std::size_t s = 0; s < chains.size(); ++s)
    for_each_transverse_step(chains[s], mesh, [&](std::size_t i) {
      turning[edge_of(chains[s][i])] = s;
      step[edge_of(chains[s][i])] = chains[s][i];
    });
  for(std::size_t s = 0; s < chains.size(); ++s)
    for(halfedge_descriptor h : chains[s]) {
      const std::size_t i = index(h);
      if(second_user[i] == none || first_user[i] != s) continue; // once per shared edge, from its first user
      const std::size_t other = second_user[i], e = edge_of(h);
      const std::size_t a = turning[e], b = a == s ? other : s;
      const std::size_t u = index(source(h, mesh)), v = index(target(h, mesh));
      if(other == s || (a != s && a != other) || !goes_straight_through(chains[b], h) || passages[u] != 2 ||
         passages[v] != 2 || straight[u] != 1 || straight[v] != 1) {
        error = "R1: separatrices " + std::to_string(s) + " and " + std::to_string(other) +
                " share an edge that is not a slanted crossing (R1')";
        return false;
      }
      out.push_back(Slanted_crossing<PolygonMesh>{step[e], a, b});
    }
  return true;
}

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
