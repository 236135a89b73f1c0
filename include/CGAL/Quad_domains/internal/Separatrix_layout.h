// The separatrices laid on the mesh while the graph is simplified: which separatrix owns each
// edge (two on a slanted crossing's edge, R1': internal/Slanted_crossings.h), the passages
// through each vertex (for R1-R3 of DESIGN.md section 2), which port each separatrix uses, and
// the hash of the pairing of ports (Sec. 3.6).
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_SEPARATRIX_LAYOUT_H
#define CGAL_QUAD_DOMAINS_INTERNAL_SEPARATRIX_LAYOUT_H

#include <CGAL/Quad_domains/Separatrix_energy.h>
#include <CGAL/Quad_domains/internal/Mesh_indices.h>
#include <CGAL/Quad_domains/internal/Slanted_crossings.h>
#include <CGAL/Quad_domains/internal/trace_separatrices.h>

#include <CGAL/assertions.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

inline std::uint64_t mix64(std::uint64_t x)
{
  // splitmix64 finalizer: a well-spread hash of port ids, for Zobrist-style XOR hashing.
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

template <class PolygonMesh>
class Separatrix_layout
{
  typedef boost::graph_traits<PolygonMesh> GT;

public:
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef std::vector<halfedge_descriptor> Chain;
  typedef std::uint32_t Id;
  static constexpr Id none = Id(-1);

  struct Separatrix
  {
    Chain halfedges;
    Separatrix_measure measure;
    double energy = 0;
    bool alive = false;
    bool frozen = false; // on a crease, in freeze mode: no move deletes it
  };

  // One passage of a separatrix through a vertex: straight (in and out opposite) or turning.
  struct Passage
  {
    Id separatrix = none;
    bool straight = true;
  };

  Separatrix_layout(const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index,
                    const Separatrix_energy<PolygonMesh>& energy)
    : mesh_(&mesh), index_(&index), energy_(&energy),
      edge_owner_(index.halfedge_bound(), none), second_owner_(index.halfedge_bound(), none),
      turning_owner_(index.halfedge_bound(), none), port_owner_(index.halfedge_bound(), none),
      passages_(index.vertex_bound()), singular_(index.vertex_bound(), 0), border_(index.vertex_bound(), 0),
      steps_(index.halfedge_bound())
  {
    // The three steps from each halfedge, looked up millions of times by the path search.
    for(halfedge_descriptor h : halfedges(mesh))
      steps_[index(h)] = Steps{straight_ahead(h, mesh), internal::left_turn(h, mesh), internal::right_turn(h, mesh),
                               energy.cost_along(h), energy.cost_across(h)};
    for(vertex_descriptor v : vertices(mesh)) {
      singular_[index(v)] = is_irregular(v, mesh) ? 1 : 0;
      border_[index(v)] = is_border(v, mesh) ? 1 : 0;
      has_border_ = has_border_ || border_[index(v)] != 0;
      if(singular_[index(v)])
        for(halfedge_descriptor h : CGAL::halfedges_around_source(v, mesh)) hash_ ^= port_hash(h); // all open
    }
  }

  /// Makes the regular vertex `v` a node with ports, as the singular vertices: an anchor of the
  /// graph (`Node_kind::anchor`), which moves keep connected. Before any separatrix is added.
  void add_anchor(vertex_descriptor v)
  {
    CGAL_precondition(alive_ == 0);
    if(singular_[(*index_)(v)]) return;
    singular_[(*index_)(v)] = 1;
    for(halfedge_descriptor h : CGAL::halfedges_around_source(v, *mesh_)) hash_ ^= port_hash(h);
  }

  /// Watches the boundary loops without singular vertices (nor anchors), from now on: each
  /// needs a separatrix ending on it, else its patch is no disk. Before any separatrix is added.
  void watch_bare_loops()
  {
    CGAL_precondition(alive_ == 0);
    loop_of_.assign(index_->vertex_bound(), none);
    loop_ends_.clear();
    for(halfedge_descriptor h : boundary_loop_anchors(*mesh_, *index_, [&](vertex_descriptor v) { return is_singular(v); })) {
      for(halfedge_descriptor g : CGAL::halfedges_around_face(h, *mesh_)) loop_of_[(*index_)(source(g, *mesh_))] = Id(loop_ends_.size());
      loop_ends_.push_back(0);
    }
    bare_loops_ = loop_ends_.size();
  }
  /// Watched loops where no live separatrix ends.
  std::size_t bare_loop_count() const { return bare_loops_; }

  const PolygonMesh& mesh() const { return *mesh_; }
  const Mesh_indices<PolygonMesh>& indices() const { return *index_; }
  const Separatrix_energy<PolygonMesh>& energy_model() const { return *energy_; }

  bool is_singular(vertex_descriptor v) const { return singular_[(*index_)(v)] != 0; }
  bool is_on_border(vertex_descriptor v) const { return border_[(*index_)(v)] != 0; }
  bool has_border() const { return has_border_; }
  /// Whether the end of a separatrix by `h` (a first or last port) is free on the boundary: a
  /// regular boundary vertex, where a move may end a separatrix anywhere else on the boundary
  /// instead. The other ends are ports of singular vertices, which moves keep connected.
  bool is_free_end(halfedge_descriptor h) const
  {
    const std::size_t v = (*index_)(source(h, *mesh_));
    return border_[v] != 0 && singular_[v] == 0;
  }
  /// The separatrix on the edge of `h` (the first laid of two on a slanted crossing's edge).
  Id edge_owner(halfedge_descriptor h) const { return edge_owner_[(*index_)(h)]; }
  /// The second separatrix on the edge of `h`, where it is a slanted crossing's; else `none`.
  Id second_owner(halfedge_descriptor h) const { return second_owner_[(*index_)(h)]; }
  /// The separatrix whose transverse step (by turn pairing) the edge of `h` is, or `none`.
  Id turning_owner(halfedge_descriptor h) const { return turning_owner_[(*index_)(h)]; }
  /// The separatrix leaving by port `h`, or `none` when the port is open.
  Id port_owner(halfedge_descriptor h) const { return port_owner_[(*index_)(h)]; }
  const std::array<Passage, 2>& passages(vertex_descriptor v) const { return passages_[(*index_)(v)].p; }
  std::size_t passage_count(vertex_descriptor v) const { return passages_[(*index_)(v)].n; }

  std::size_t number_of_separatrices() const { return separatrices_.size(); }
  const Separatrix& separatrix(Id s) const { return separatrices_[s]; }
  /// The port at each end: the first halfedge, and the opposite of the last one.
  halfedge_descriptor first_port(Id s) const { return separatrices_[s].halfedges.front(); }
  halfedge_descriptor last_port(Id s) const { return opposite(separatrices_[s].halfedges.back(), *mesh_); }

  double total_energy() const { return total_energy_; }
  Separatrix_measure total_measure() const
  {
    Separatrix_measure m;
    for(const Separatrix& s : separatrices_)
      if(s.alive) m += s.measure;
    return m;
  }
  std::size_t alive_count() const { return alive_; }
  /// Crossings: vertices with two straight passages, and slanted crossings' edges.
  std::size_t crossing_count() const { return crossings_ + slanted_; }
  /// Slanted crossings: edges with two separatrices (R1').
  std::size_t slanted_count() const { return slanted_; }
  /// Ends free on the boundary, of the live separatrices.
  std::size_t free_end_count() const { return free_ends_; }
  /// XOR of a hash per pair of connected ports and per open port (Sec. 3.6); a free end counts
  /// as a port, so where on the boundary a separatrix ends is part of its configuration.
  std::uint64_t configuration_hash() const { return hash_; }

  /// Lays a new separatrix; returns its id.
  Id add(Chain chain, bool frozen = false)
  {
    const Id s = Id(separatrices_.size());
    separatrices_.emplace_back();
    separatrices_[s].halfedges = std::move(chain);
    separatrices_[s].measure = energy_->measure(separatrices_[s].halfedges);
    separatrices_[s].energy = separatrices_[s].measure.energy(energy_->k());
    separatrices_[s].frozen = frozen;
    revive(s);
    return s;
  }

  /// Takes separatrix `s` off the mesh (its ports become open); `revive` puts it back.
  void kill(Id s)
  {
    Separatrix& sep = separatrices_[s];
    CGAL_precondition(sep.alive);
    sep.alive = false;
    --alive_;
    total_energy_ -= sep.energy;
    for(halfedge_descriptor h : sep.halfedges) {
      const std::size_t i = (*index_)(h), o = (*index_)(opposite(h, *mesh_));
      if(second_owner_[i] != none) --slanted_;
      edge_owner_[i] = edge_owner_[o] = edge_owner_[i] == s ? second_owner_[i] : edge_owner_[i];
      second_owner_[i] = second_owner_[o] = none;
    }
    set_turning_owner(sep.halfedges, none);
    for_each_passage(sep.halfedges, [&](vertex_descriptor v, bool) {
      Vertex_passages& vp = passages_[(*index_)(v)];
      CGAL_assertion(vp.n > 0 && (vp.p[0].separatrix == s || vp.p[vp.n - 1].separatrix == s));
      if(vp.n == 2 && vp.p[0].straight && vp.p[1].straight) --crossings_;
      if(vp.n == 2 && vp.p[0].separatrix == s) vp.p[0] = vp.p[1];
      --vp.n;
    });
    set_port(first_port(s), none);
    set_port(last_port(s), none);
    free_ends_ -= free_ends(s);
    count_loop_ends(s, -1);
    toggle_hash(s);
  }

  void revive(Id s)
  {
    Separatrix& sep = separatrices_[s];
    CGAL_precondition(!sep.alive);
    sep.alive = true;
    ++alive_;
    total_energy_ += sep.energy;
    for(halfedge_descriptor h : sep.halfedges) {
      const std::size_t i = (*index_)(h), o = (*index_)(opposite(h, *mesh_));
      std::vector<Id>& owner = edge_owner_[i] == none ? edge_owner_ : second_owner_;
      CGAL_assertion(owner[i] == none);
      owner[i] = owner[o] = s;
      if(second_owner_[i] != none) ++slanted_;
    }
    set_turning_owner(sep.halfedges, s);
    for_each_passage(sep.halfedges, [&](vertex_descriptor v, bool straight) {
      Vertex_passages& vp = passages_[(*index_)(v)];
      CGAL_assertion(vp.n < 2);
      vp.p[vp.n++] = Passage{s, straight};
      if(vp.n == 2 && vp.p[0].straight && vp.p[1].straight) ++crossings_;
    });
    set_port(first_port(s), s);
    set_port(last_port(s), s);
    free_ends_ += free_ends(s);
    count_loop_ends(s, +1);
    toggle_hash(s);
  }

  /// Removes the separatrices added last, down to `count` (they must be dead).
  void truncate(std::size_t count)
  {
    while(separatrices_.size() > count) {
      CGAL_precondition(!separatrices_.back().alive);
      separatrices_.pop_back();
    }
  }

  /// Calls `f(vertex, straight)` for every interior vertex of `chain`.
  template <class F>
  void for_each_passage(const Chain& chain, const F& f) const
  {
    for(std::size_t i = 0; i + 1 < chain.size(); ++i)
      f(target(chain[i], *mesh_), chain[i + 1] == straight(chain[i]));
  }

  halfedge_descriptor straight(halfedge_descriptor h) const { return steps_[(*index_)(h)].straight; }
  halfedge_descriptor left_turn(halfedge_descriptor h) const { return steps_[(*index_)(h)].left; }
  halfedge_descriptor right_turn(halfedge_descriptor h) const { return steps_[(*index_)(h)].right; }
  /// The energies of `h` as an F step and as an S step (Separatrix_energy).
  double cost_along(halfedge_descriptor h) const { return steps_[(*index_)(h)].along; }
  double cost_across(halfedge_descriptor h) const { return steps_[(*index_)(h)].across; }

  std::uint64_t port_hash(halfedge_descriptor h) const { return mix64(2 * std::uint64_t((*index_)(h)) + 1); }
  std::uint64_t pair_hash(halfedge_descriptor a, halfedge_descriptor b) const
  {
    std::uint64_t x = (*index_)(a), y = (*index_)(b);
    if(x > y) std::swap(x, y);
    return mix64((x << 32) ^ y ^ 0x5bd1e995ULL);
  }

private:
  struct Steps
  {
    halfedge_descriptor straight, left, right;
    double along, across;
  };

  struct Vertex_passages
  {
    std::array<Passage, 2> p;
    unsigned char n = 0;
  };

  void set_port(halfedge_descriptor h, Id s) { port_owner_[(*index_)(h)] = s; }
  void set_turning_owner(const Chain& chain, Id s)
  {
    for_each_transverse_step(chain, *mesh_, [&](std::size_t k) {
      turning_owner_[(*index_)(chain[k])] = turning_owner_[(*index_)(opposite(chain[k], *mesh_))] = s;
    });
  }
  void count_loop_ends(Id s, int change)
  {
    if(loop_of_.empty()) return;
    for(halfedge_descriptor h : {first_port(s), last_port(s)}) {
      const Id loop = loop_of_[(*index_)(source(h, *mesh_))];
      if(loop == none) continue;
      if(change > 0 && loop_ends_[loop]++ == 0) --bare_loops_;
      if(change < 0 && --loop_ends_[loop] == 0) ++bare_loops_;
    }
  }
  std::size_t free_ends(Id s) const { return (is_free_end(first_port(s)) ? 1 : 0) + (is_free_end(last_port(s)) ? 1 : 0); }

  // The terms of a separatrix in the hash: its pair in, its two ports no longer open (or back).
  void toggle_hash(Id s) { hash_ ^= pair_hash(first_port(s), last_port(s)) ^ port_hash(first_port(s)) ^ port_hash(last_port(s)); }

  const PolygonMesh* mesh_;
  const Mesh_indices<PolygonMesh>* index_;
  const Separatrix_energy<PolygonMesh>* energy_;
  std::vector<Separatrix> separatrices_;
  std::vector<Id> edge_owner_;    // per halfedge, both of an edge
  std::vector<Id> second_owner_;  // per halfedge: the other separatrix of a slanted crossing
  std::vector<Id> turning_owner_; // per halfedge: the separatrix whose transverse step it is
  std::vector<Id> port_owner_;  // per halfedge leaving a singular vertex, or a free end
  std::vector<Vertex_passages> passages_;
  std::vector<char> singular_, border_;
  std::vector<Steps> steps_;
  double total_energy_ = 0;
  std::size_t alive_ = 0, crossings_ = 0, slanted_ = 0, free_ends_ = 0;
  bool has_border_ = false;
  std::vector<Id> loop_of_;            // per vertex, its watched boundary loop or none
  std::vector<std::size_t> loop_ends_; // per watched loop, the live separatrix ends on it
  std::size_t bare_loops_ = 0;
  std::uint64_t hash_ = 0;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
