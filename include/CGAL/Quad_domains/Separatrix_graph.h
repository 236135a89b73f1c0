// The graph of separatrices of a quad mesh (Sec. 3.1, 3.8): nodes are singular vertices and
// crossings, arcs are the pieces of separatrices between nodes, and the ports of every node are
// kept in counter-clockwise order (a rotation system). Patches are the faces of the graph on
// the surface.
#ifndef CGAL_QUAD_DOMAINS_SEPARATRIX_GRAPH_H
#define CGAL_QUAD_DOMAINS_SEPARATRIX_GRAPH_H

#include <CGAL/Quad_domains/internal/Mesh_indices.h>
#include <CGAL/Quad_domains/internal/Mesh_topology.h>
#include <CGAL/Quad_domains/internal/Slanted_crossings.h>
#include <CGAL/Quad_domains/internal/trace_separatrices.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Iterator_range.h>
#include <CGAL/property_map.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/property_map/property_map.hpp>

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// What a node of the separatrix graph is.
enum class Node_kind {
  singular, ///< an irregular vertex of the mesh (Sec. 3.8)
  crossing, ///< a regular vertex where two separatrix passages cross; for a slanted crossing (R1', see `Separatrix_graph::number_of_slanted_crossings()`), the vertex where one turns onto the edge both run along
  boundary, ///< a regular boundary vertex where a separatrix ends
  anchor    ///< a regular vertex made a node so that every patch can be a disk: on a closed component without singular vertices (a torus) the node whose separatrices go round its two grid loops; on a boundary loop without singular vertices its first vertex (of its first border halfedge in the mesh's order), where a separatrix ends
};

/// The graph of separatrices of a quad mesh.
///
/// Nodes and arcs form a `boost::adjacency_list` (`graph()`); each arc keeps its chain of mesh
/// halfedges, oriented from its source node to its target node. Both ends of every arc are
/// *darts*: dart `2a` leaves arc `a`'s source node along the arc, dart `2a + 1` leaves its
/// target node backwards. Around each node the darts are listed counter-clockwise, seen with the
/// mesh's orientation (`rotation()`); the same order as `boost::graph_traits` edges is
/// `planar_embedding()`, a model of Boost.Graph's `PlanarEmbedding`.
///
/// The graph is built from the separatrices given as halfedge chains, each from a port (an
/// outgoing halfedge of a singular vertex) to a port or to the boundary; the chains must obey
/// R1-R3 (no shared edge, regular interior vertices, at most two passages per vertex, both
/// straight where there are two), with one exception, R1': an edge may be the transverse step
/// of one separatrix and a straight step of another whose two passages are the only ones at its
/// endpoints (a slanted crossing, one node). `extract_separatrix_graph()` traces the chains of an
/// input mesh, which go straight everywhere.
template <class PolygonMesh>
class Separatrix_graph
{
  typedef boost::graph_traits<PolygonMesh> GT;

public:
  /// A vertex of the mesh.
  typedef typename GT::vertex_descriptor vertex_descriptor;
  /// A halfedge of the mesh.
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  /// An edge of the mesh.
  typedef typename GT::edge_descriptor edge_descriptor;
  /// A face of the mesh.
  typedef typename GT::face_descriptor face_descriptor;
  /// A path of mesh halfedges, each starting at the target of the one before.
  typedef std::vector<halfedge_descriptor> Halfedge_chain;

  /// The index of no node, arc, separatrix, dart or patch.
  static constexpr std::size_t none = std::size_t(-1);

  /// A node: an irregular mesh vertex, or one where separatrices cross or end (the vertex bundle of `Graph`).
  struct Node
  {
    vertex_descriptor vertex; ///< the mesh vertex
    Node_kind kind; ///< why the vertex is a node
    std::size_t valence; ///< number of mesh edges at the vertex
  };

  /// An arc: the piece of one separatrix between two consecutive nodes on it (the edge bundle of `Graph`).
  struct Arc
  {
    Halfedge_chain halfedges; ///< from `source_node` to `target_node`
    std::size_t source_node = none; ///< index of its first node (`none` only in a default-constructed `Arc`)
    std::size_t target_node = none; ///< index of its last node (`none` only in a default-constructed `Arc`)
    std::size_t separatrix = none; ///< index of the separatrix it is a piece of
    std::size_t index = none; ///< position in `arc()` order; the edge index of the graph
  };

  /// The Boost graph: nodes as vertices, arcs as undirected edges (self-loops and parallel arcs allowed).
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS, Node, Arc> Graph;
  /// A node of `graph()`: the node's index itself (`vecS`).
  typedef typename boost::graph_traits<Graph>::vertex_descriptor node_descriptor;
  /// An arc of `graph()`; `arc_descriptor_of()` gives it from the arc's index.
  typedef typename boost::graph_traits<Graph>::edge_descriptor arc_descriptor;

  /// A separatrix: one of the constructor's halfedge chains, cut into arcs at the nodes on it.
  struct Separatrix
  {
    Halfedge_chain halfedges;      ///< port to port (or port to boundary)
    std::vector<std::size_t> arcs; ///< in chain order
    bool on_boundary = false;      ///< every edge is a boundary edge
    bool on_crease = false;        ///< every edge is marked in the crease map (Sec. 3.7)
  };

  /// A patch: a maximal set of mesh faces connected across edges on no separatrix (a face of the graph on the surface).
  struct Patch
  {
    std::size_t faces = 0;            ///< number of mesh faces in the patch
    std::vector<std::vector<std::size_t>> boundary; ///< loops of darts, the patch on their left
    std::size_t corners = 0;          ///< node corners met along the boundary
    long euler_characteristic = 0;    ///< of the patch cut open along the separatrices
    std::size_t singular_inside = 0;  ///< singular vertices not on the patch boundary
    /// A topological disk: Euler characteristic 1 and one boundary loop.
    bool is_disk() const { return euler_characteristic == 1 && boundary.size() == 1; }
    /// A topological rectangle: a disk with four corners and no singularity inside.
    bool is_rectangle() const { return is_disk() && corners == 4 && singular_inside == 0; }
  };

  /// Per node index, the arcs around the node counter-clockwise: the storage `Planar_embedding` reads.
  typedef std::vector<std::vector<arc_descriptor>> Embedding_storage;
  /// Property map from a node to its arcs counter-clockwise, a model of Boost's `PlanarEmbedding` (see `planar_embedding()`).
  typedef boost::iterator_property_map<typename Embedding_storage::const_iterator,
                                       typename boost::property_map<Graph, boost::vertex_index_t>::const_type>
      Planar_embedding;

  /// Builds the graph of the halfedge chains `separatrices` (non-empty, obeying R1-R3) on `mesh`, which
  /// must outlive it; `ecm`, an edge property map to `bool`, marks the crease edges (`Separatrix::on_crease`).
  template <class EdgeIsConstrainedMap>
  Separatrix_graph(const PolygonMesh& mesh, std::vector<Halfedge_chain> separatrices, EdgeIsConstrainedMap ecm)
    : mesh_(&mesh), index_(mesh)
  {
    build(std::move(separatrices), ecm);
  }

  /// Builds the graph with no crease edges (`Separatrix::on_crease` is `false`).
  Separatrix_graph(const PolygonMesh& mesh, std::vector<Halfedge_chain> separatrices)
    : Separatrix_graph(mesh, std::move(separatrices), CGAL::Static_boolean_property_map<edge_descriptor, false>())
  {}

  // Graphs are large: move them, never copy by accident. Boost's adjacency_list has no move
  // operations (it copies), so edge descriptors are bound again to the new graph's edges.
  Separatrix_graph(const Separatrix_graph&) = delete;
  Separatrix_graph& operator=(const Separatrix_graph&) = delete;
  /// Move constructor; `other` may then only be assigned to or destroyed.
  Separatrix_graph(Separatrix_graph&& other) noexcept(false) { *this = std::move(other); }
  /// Move assignment; `other` may then only be assigned to or destroyed.
  Separatrix_graph& operator=(Separatrix_graph&& other)
  {
    mesh_ = other.mesh_;
    index_ = std::move(other.index_);
    topology_ = other.topology_;
    graph_ = std::move(other.graph_);
    separatrices_ = std::move(other.separatrices_);
    patches_ = std::move(other.patches_);
    irregular_ = std::move(other.irregular_);
    node_of_vertex_ = std::move(other.node_of_vertex_);
    halfedge_separatrix_ = std::move(other.halfedge_separatrix_);
    halfedge_arc_ = std::move(other.halfedge_arc_);
    halfedge_dart_ = std::move(other.halfedge_dart_);
    slanted_ = std::move(other.slanted_);
    halfedge_slant_ = std::move(other.halfedge_slant_);
    face_patch_ = std::move(other.face_patch_);
    rotation_ = std::move(other.rotation_);
    rotation_position_ = std::move(other.rotation_position_);
    arcs_.assign(num_edges(graph_), arc_descriptor());
    for(arc_descriptor e : CGAL::make_range(edges(graph_))) arcs_[graph_[e].index] = e;
    embedding_.assign(rotation_.size(), {});
    for(std::size_t n = 0; n < rotation_.size(); ++n)
      for(std::size_t d : rotation_[n]) embedding_[n].push_back(arcs_[arc_of_dart(d)]);
    return *this;
  }

  /// The separatrices as halfedge chains, as the constructor takes them.
  std::vector<Halfedge_chain> halfedge_chains() const
  {
    std::vector<Halfedge_chain> c;
    for(const Separatrix& s : separatrices_) c.push_back(s.halfedges);
    return c;
  }

  /// The mesh the graph lies on.
  const PolygonMesh& mesh() const { return *mesh_; }
  /// The Boost graph of nodes and arcs.
  const Graph& graph() const { return graph_; }
  /// The dense indices of the mesh's vertices, halfedges and faces that the graph's per-element tables use.
  const internal::Mesh_indices<PolygonMesh>& indices() const { return index_; }

  // ---- nodes
  /// Number of nodes; node indices run from 0 to this minus 1.
  std::size_t number_of_nodes() const { return num_vertices(graph_); }
  /// The node of index `n`.
  const Node& node(std::size_t n) const { return graph_[node_descriptor(n)]; }
  /// The node at mesh vertex `v`, or `none`.
  std::size_t node_of_vertex(vertex_descriptor v) const { return node_of_vertex_[index_(v)]; }
  /// Whether mesh vertex `v` is irregular: valence != 4 inside, != 3 on the boundary (isolated vertices are not).
  bool is_singular(vertex_descriptor v) const { return irregular_[index_(v)] != 0; }
  /// Number of nodes of kind `Node_kind::singular`.
  std::size_t number_of_singular_nodes() const { return count_nodes(Node_kind::singular); }
  /// Number of nodes of kind `Node_kind::crossing`.
  std::size_t number_of_crossings() const { return count_nodes(Node_kind::crossing); }
  /// Number of nodes of kind `Node_kind::anchor`.
  std::size_t number_of_anchors() const { return count_nodes(Node_kind::anchor); }
  /// Singular nodes by valence.
  std::map<std::size_t, std::size_t> singular_valences() const
  {
    std::map<std::size_t, std::size_t> m;
    for(std::size_t n = 0; n < number_of_nodes(); ++n)
      if(node(n).kind == Node_kind::singular) ++m[node(n).valence];
    return m;
  }

  // ---- arcs and separatrices
  /// Number of arcs; arc indices (`Arc::index`) run from 0 to this minus 1.
  std::size_t number_of_arcs() const { return arcs_.size(); }
  /// The edge of `graph()` of arc index `a`.
  arc_descriptor arc_descriptor_of(std::size_t a) const { return arcs_[a]; }
  /// The arc of index `a`.
  const Arc& arc(std::size_t a) const { return graph_[arcs_[a]]; }
  /// Number of separatrices; separatrix indices run from 0 to this minus 1.
  std::size_t number_of_separatrices() const { return separatrices_.size(); }
  /// The separatrix of index `s`: the constructor's chain `s`.
  const Separatrix& separatrix(std::size_t s) const { return separatrices_[s]; }
  /// All separatrices, by index.
  const std::vector<Separatrix>& separatrices() const { return separatrices_; }
  /// Total number of mesh edges on separatrices.
  std::size_t total_separatrix_length() const
  {
    std::size_t n = 0;
    for(const Separatrix& s : separatrices_) n += s.halfedges.size();
    return n;
  }
  /// Number of slanted crossings (R1'): edges shared by two separatrices, the transverse step of
  /// one and a straight step of the other. Each is one node of kind `Node_kind::crossing`, at
  /// the vertex where the first separatrix turns onto the edge.
  std::size_t number_of_slanted_crossings() const { return slanted_.size(); }
  /// The separatrix whose transverse step the edge of `h` is, when that edge is a slanted
  /// crossing's; `none` otherwise.
  std::size_t slanted_separatrix_of_halfedge(halfedge_descriptor h) const
  {
    const std::size_t x = halfedge_slant_[index_(h)];
    return x == none ? none : slanted_[x].turning;
  }
  /// The separatrix through the edge of `h`, or `none` (on a slanted crossing's edge: the one
  /// that goes straight along it).
  std::size_t separatrix_of_halfedge(halfedge_descriptor h) const { return halfedge_separatrix_[index_(h)]; }
  /// The arc through the edge of `h`, or `none` (on a slanted crossing's edge: the straight separatrix's).
  std::size_t arc_of_halfedge(halfedge_descriptor h) const { return halfedge_arc_[index_(h)]; }

  // ---- darts and the rotation system
  /// The arc index of dart `d`.
  static std::size_t arc_of_dart(std::size_t d) { return d / 2; }
  /// The dart at the other end of `d`'s arc.
  static std::size_t opposite_dart(std::size_t d) { return d ^ 1; }
  /// Whether `d` leaves its arc's source node (`d` even).
  static bool is_forward_dart(std::size_t d) { return (d & 1) == 0; }
  /// Number of darts: twice the number of arcs.
  std::size_t number_of_darts() const { return 2 * arcs_.size(); }
  /// The node that dart `d` leaves.
  std::size_t dart_origin(std::size_t d) const
  {
    return is_forward_dart(d) ? arc(d / 2).source_node : arc(d / 2).target_node;
  }
  /// The node at the other end of dart `d`'s arc.
  std::size_t dart_target(std::size_t d) const { return dart_origin(opposite_dart(d)); }
  /// The mesh halfedge leaving the dart's origin along the dart.
  halfedge_descriptor dart_halfedge(std::size_t d) const
  {
    const Halfedge_chain& c = arc(d / 2).halfedges;
    return is_forward_dart(d) ? c.front() : opposite(c.back(), *mesh_);
  }
  /// A halfedge along dart `d` whose face (or border) is on the dart's left: the first one, or
  /// the first not on the edge of a slanted crossing, which the patch on the left of the
  /// straight separatrix's dart may not touch.
  halfedge_descriptor dart_face_halfedge(std::size_t d) const
  {
    const Halfedge_chain& c = arc(d / 2).halfedges;
    for(std::size_t k = 0; k < c.size(); ++k) {
      const halfedge_descriptor h = is_forward_dart(d) ? c[k] : opposite(c[c.size() - 1 - k], *mesh_);
      if(halfedge_slant_[index_(h)] == none) return h;
    }
    return dart_halfedge(d);
  }
  /// The dart that leaves along `h`, or `none` (on the edge of a slanted crossing: the dart of
  /// the separatrix that goes straight along it).
  std::size_t dart_of_halfedge(halfedge_descriptor h) const { return halfedge_dart_[index_(h)]; }
  /// The darts around node `n`, counter-clockwise.
  const std::vector<std::size_t>& rotation(std::size_t n) const { return rotation_[n]; }
  /// The position of dart `d` in `rotation(dart_origin(d))`.
  std::size_t position_in_rotation(std::size_t d) const { return rotation_position_[d]; }
  /// The next dart along the boundary of the face on the left of `d`.
  std::size_t next_dart_in_face(std::size_t d) const
  {
    const std::size_t r = opposite_dart(d);
    const std::vector<std::size_t>& rot = rotation_[dart_origin(r)];
    return rot[(rotation_position_[r] + rot.size() - 1) % rot.size()];
  }
  /// The patch on the left of `d` (`none` for the outer side of a boundary arc).
  std::size_t dart_left_patch(std::size_t d) const
  {
    const halfedge_descriptor h = dart_face_halfedge(d);
    return is_border(h, *mesh_) ? none : patch_of_face(face(h, *mesh_));
  }
  /// The rotation system as a Boost `PlanarEmbedding`: the arcs around each node, counter-clockwise.
  /// (`boost::planar_face_traversal` assumes no self-loop; split them first where there are some.)
  Planar_embedding planar_embedding() const
  {
    return Planar_embedding(embedding_.begin(), get(boost::vertex_index, graph_));
  }
  /// Edge index map for `boost::planar_face_traversal`.
  typename boost::property_map<Graph, std::size_t Arc::*>::const_type arc_index_map() const
  {
    return get(&Arc::index, graph_);
  }

  // ---- patches
  /// Number of patches; patch indices run from 0 to this minus 1.
  std::size_t number_of_patches() const { return patches_.size(); }
  /// The patch of index `p`.
  const Patch& patch(std::size_t p) const { return patches_[p]; }
  /// The patch containing mesh face `f`.
  std::size_t patch_of_face(face_descriptor f) const { return face_patch_[index_(f)]; }
  /// Number of patches that are topological rectangles (`Patch::is_rectangle()`).
  std::size_t number_of_rectangular_patches() const
  {
    std::size_t n = 0;
    for(const Patch& p : patches_) n += p.is_rectangle() ? 1 : 0;
    return n;
  }

  // ---- the surface
  /// Genus of the mesh, summed over its components.
  std::size_t genus() const { return std::size_t(topology_.genus); }
  /// Number of connected components of the mesh that have a face.
  std::size_t number_of_components() const { return topology_.components; }
  /// Number of boundary loops of the mesh.
  std::size_t number_of_boundary_loops() const { return topology_.boundary_loops; }
  /// The fewest patches a layout with these singularities can have on a closed mesh:
  /// S + A - 2c + 2g, from P = X + S + A - 2c + 2g (A anchors: one per torus without singularities).
  long patch_floor() const
  {
    return long(number_of_singular_nodes()) + long(number_of_anchors()) - 2 * long(topology_.components) + 2 * topology_.genus;
  }

private:
  std::size_t count_nodes(Node_kind k) const
  {
    std::size_t c = 0;
    for(std::size_t n = 0; n < number_of_nodes(); ++n) c += node(n).kind == k ? 1 : 0;
    return c;
  }

  bool is_cut(halfedge_descriptor h) const
  {
    return halfedge_separatrix_[index_(h)] != none || is_border_edge(h, *mesh_);
  }

  template <class EdgeIsConstrainedMap>
  void build(std::vector<Halfedge_chain> chains, EdgeIsConstrainedMap ecm);
  void build_nodes(const std::vector<Halfedge_chain>& chains);
  void build_arcs(const std::vector<Halfedge_chain>& chains);
  void build_rotation();
  void build_patches();

  const PolygonMesh* mesh_ = nullptr;
  internal::Mesh_indices<PolygonMesh> index_;
  internal::Mesh_topology topology_;
  Graph graph_;
  std::vector<arc_descriptor> arcs_;
  std::vector<Separatrix> separatrices_;
  std::vector<Patch> patches_;
  std::vector<char> irregular_;                  // per vertex
  std::vector<std::size_t> node_of_vertex_;      // per vertex
  std::vector<std::size_t> halfedge_separatrix_; // per halfedge (both of an edge)
  std::vector<std::size_t> halfedge_arc_;        // per halfedge (both of an edge)
  std::vector<std::size_t> halfedge_dart_;       // per halfedge: the dart leaving along it
  typedef internal::Slanted_crossing<PolygonMesh> Slant;
  std::vector<Slant> slanted_;
  std::vector<std::size_t> halfedge_slant_;      // per halfedge: its slanted crossing, or none
  std::vector<std::size_t> face_patch_;          // per face
  std::vector<std::vector<std::size_t>> rotation_;
  std::vector<std::size_t> rotation_position_;   // per dart
  Embedding_storage embedding_;
};

template <class PolygonMesh>
template <class EdgeIsConstrainedMap>
void Separatrix_graph<PolygonMesh>::build(std::vector<Halfedge_chain> chains, EdgeIsConstrainedMap ecm)
{
  topology_ = internal::compute_mesh_topology(*mesh_, index_);
  irregular_.assign(index_.vertex_bound(), 0);
  for(vertex_descriptor v : vertices(*mesh_)) irregular_[index_(v)] = internal::is_irregular(v, *mesh_) ? 1 : 0;

  halfedge_separatrix_.assign(index_.halfedge_bound(), none);
  std::vector<std::size_t> second(index_.halfedge_bound(), none);
  separatrices_.resize(chains.size());
  for(std::size_t s = 0; s < chains.size(); ++s) {
    CGAL_precondition(!chains[s].empty());
    bool boundary = true, crease = true;
    for(halfedge_descriptor h : chains[s]) {
      std::vector<std::size_t>& user = halfedge_separatrix_[index_(h)] == none ? halfedge_separatrix_ : second;
      CGAL_precondition_msg(user[index_(h)] == none, "R1: an edge carries three separatrices");
      user[index_(h)] = user[index_(opposite(h, *mesh_))] = s;
      boundary = boundary && is_border_edge(h, *mesh_);
      crease = crease && get(ecm, edge(h, *mesh_));
    }
    separatrices_[s].on_boundary = boundary;
    separatrices_[s].on_crease = crease;
  }
  std::string error;
  slanted_.clear();
  const bool r1 = internal::find_slanted_crossings(chains, *mesh_, index_, halfedge_separatrix_, second, slanted_, error);
  CGAL_precondition_msg(r1, error.c_str());
  (void)r1;
  halfedge_slant_.assign(index_.halfedge_bound(), none);
  for(std::size_t i = 0; i < slanted_.size(); ++i) {
    // The separatrix that goes straight along the edge is the one the per-halfedge tables name.
    const halfedge_descriptor e = slanted_[i].edge;
    halfedge_separatrix_[index_(e)] = halfedge_separatrix_[index_(opposite(e, *mesh_))] = slanted_[i].straight;
    halfedge_slant_[index_(e)] = halfedge_slant_[index_(opposite(e, *mesh_))] = i;
  }
  build_nodes(chains);
  build_arcs(chains);
  for(std::size_t s = 0; s < chains.size(); ++s) separatrices_[s].halfedges = std::move(chains[s]);
  build_rotation();
  build_patches();
}

template <class PolygonMesh>
void Separatrix_graph<PolygonMesh>::build_nodes(const std::vector<Halfedge_chain>& chains)
{
  // Passages through each vertex, and chain ends: every chain end is a node.
  std::vector<unsigned char> passages(index_.vertex_bound(), 0), is_end(index_.vertex_bound(), 0);
  for(const Halfedge_chain& c : chains) {
    is_end[index_(source(c.front(), *mesh_))] = 1;
    is_end[index_(target(c.back(), *mesh_))] = 1;
    for(std::size_t i = 0; i + 1 < c.size(); ++i) {
      unsigned char& p = passages[index_(target(c[i], *mesh_))];
      CGAL_precondition_msg(p < 2, "R3: more than two separatrix passages at a vertex");
      ++p;
    }
  }
  // A slanted crossing is one node, at the vertex where its turning separatrix enters the edge.
  std::vector<char> slant_far_end(index_.vertex_bound(), 0);
  for(const Slant& x : slanted_) slant_far_end[index_(target(x.edge, *mesh_))] = 1;
  node_of_vertex_.assign(index_.vertex_bound(), none);
  std::vector<char> loop_anchor(index_.vertex_bound(), 0);
  for(halfedge_descriptor h : internal::boundary_loop_anchors(*mesh_, index_, [&](vertex_descriptor v) { return irregular_[index_(v)] != 0; }))
    loop_anchor[index_(source(h, *mesh_))] = 1;
  for(vertex_descriptor v : vertices(*mesh_)) {
    const std::size_t i = index_(v);
    Node_kind kind;
    if(irregular_[i]) {
      CGAL_precondition_msg(passages[i] == 0, "R2: a separatrix passes through a singular vertex");
      kind = Node_kind::singular;
    } else if(passages[i] == 2 && !slant_far_end[i]) {
      kind = Node_kind::crossing;
    } else if(is_end[i]) {
      CGAL_precondition(!slant_far_end[i]);
      kind = is_border(v, *mesh_) && !loop_anchor[i] ? Node_kind::boundary : Node_kind::anchor;
    } else {
      continue;
    }
    node_of_vertex_[i] = add_vertex(Node{v, kind, internal::valence(v, *mesh_)}, graph_);
  }
}

template <class PolygonMesh>
void Separatrix_graph<PolygonMesh>::build_arcs(const std::vector<Halfedge_chain>& chains)
{
  halfedge_arc_.assign(index_.halfedge_bound(), none);
  for(std::size_t s = 0; s < chains.size(); ++s) {
    std::size_t from = node_of_vertex_[index_(source(chains[s].front(), *mesh_))];
    Arc a;
    for(halfedge_descriptor h : chains[s]) {
      a.halfedges.push_back(h);
      const std::size_t to = node_of_vertex_[index_(target(h, *mesh_))];
      if(to == none) continue;
      a.source_node = from;
      a.target_node = to;
      a.separatrix = s;
      a.index = arcs_.size();
      for(halfedge_descriptor g : a.halfedges) {
        const std::size_t x = halfedge_slant_[index_(g)];
        if(x != none) (slanted_[x].turning == s ? slanted_[x].turning_arc : slanted_[x].straight_arc) = a.index;
        if(x == none || slanted_[x].straight == s) halfedge_arc_[index_(g)] = halfedge_arc_[index_(opposite(g, *mesh_))] = a.index;
      }
      separatrices_[s].arcs.push_back(a.index);
      arcs_.push_back(add_edge(node_descriptor(from), node_descriptor(to), a, graph_).first);
      a = Arc();
      from = to;
    }
    CGAL_postcondition(a.halfedges.empty());
  }
}

template <class PolygonMesh>
void Separatrix_graph<PolygonMesh>::build_rotation()
{
  halfedge_dart_.assign(index_.halfedge_bound(), none);
  for(std::size_t d = 0; d < number_of_darts(); ++d) {
    const std::size_t i = index_(dart_halfedge(d)), x = halfedge_slant_[i];
    if(x != none) (arc_of_dart(d) == slanted_[x].turning_arc ? slanted_[x].turning_dart : slanted_[x].straight_dart) = d;
    if(x == none || arc_of_dart(d) == slanted_[x].straight_arc) halfedge_dart_[i] = d;
  }

  rotation_.assign(number_of_nodes(), {});
  embedding_.assign(number_of_nodes(), {});
  rotation_position_.assign(number_of_darts(), none);
  for(std::size_t n = 0; n < number_of_nodes(); ++n) {
    // Counter-clockwise around the vertex: the next outgoing halfedge is opposite(prev(h)),
    // sweeping face(h) (faces are counter-clockwise, on the left of their halfedges).
    const halfedge_descriptor start = opposite(halfedge(node(n).vertex, *mesh_), *mesh_);
    halfedge_descriptor h = start;
    do {
      const std::size_t d = halfedge_dart_[index_(h)], x = halfedge_slant_[index_(h)];
      std::size_t darts[2] = {d, none};
      if(x != none && slanted_[x].edge == h) {
        // Both leave along the shared edge; counter-clockwise, the straight one comes first
        // when the turning one turns left at the edge's far end.
        const Halfedge_chain& turning = arc(slanted_[x].turning_arc).halfedges;
        const bool left = turning.size() > 1 && turning[1] == next(h, *mesh_);
        darts[left ? 0 : 1] = slanted_[x].straight_dart;
        darts[left ? 1 : 0] = slanted_[x].turning_dart;
      }
      for(std::size_t k : darts) {
        if(k == none) continue;
        rotation_position_[k] = rotation_[n].size();
        rotation_[n].push_back(k);
        embedding_[n].push_back(arcs_[arc_of_dart(k)]);
      }
      h = opposite(prev(h, *mesh_), *mesh_);
    } while(h != start);
  }
}

template <class PolygonMesh>
void Separatrix_graph<PolygonMesh>::build_patches()
{
  // Faces connected across edges that carry no separatrix.
  face_patch_.assign(index_.face_bound(), none);
  std::vector<face_descriptor> stack;
  for(face_descriptor f : faces(*mesh_)) {
    if(face_patch_[index_(f)] != none) continue;
    const std::size_t p = patches_.size();
    patches_.emplace_back();
    face_patch_[index_(f)] = p;
    stack.push_back(f);
    while(!stack.empty()) {
      const face_descriptor g = stack.back();
      stack.pop_back();
      ++patches_[p].faces;
      for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(g, *mesh_), *mesh_)) {
        if(is_cut(h)) continue;
        const face_descriptor n = face(opposite(h, *mesh_), *mesh_);
        if(face_patch_[index_(n)] == none) {
          face_patch_[index_(n)] = p;
          stack.push_back(n);
        }
      }
    }
  }

  // Boundary loops of darts.
  std::vector<char> visited(number_of_darts(), 0);
  for(std::size_t d0 = 0; d0 < number_of_darts(); ++d0) {
    const std::size_t p = dart_left_patch(d0);
    if(visited[d0] || p == none) continue;
    std::vector<std::size_t> loop;
    for(std::size_t d = d0; !visited[d]; d = next_dart_in_face(d)) {
      CGAL_assertion(dart_left_patch(d) == p);
      visited[d] = 1;
      loop.push_back(d);
    }
    CGAL_assertion(loop.front() == d0);
    patches_[p].corners += loop.size();
    patches_[p].boundary.push_back(std::move(loop));
  }

  // Euler characteristic of each patch cut open along the separatrices: wedges - edges + faces.
  // A wedge (vertex of the cut patch) is counted at its first corner after a cut edge; a vertex
  // without any cut edge is one wedge.
  std::vector<long> twice_edges(patches_.size(), 0), wedges(patches_.size(), 0);
  std::vector<char> vertex_cut(index_.vertex_bound(), 0);
  for(halfedge_descriptor h : halfedges(*mesh_)) {
    if(is_cut(h)) vertex_cut[index_(target(h, *mesh_))] = 1;
    if(is_border(h, *mesh_)) continue;
    const std::size_t p = face_patch_[index_(face(h, *mesh_))];
    twice_edges[p] += is_cut(h) ? 2 : 1;
    if(is_cut(h)) ++wedges[p];
  }
  for(vertex_descriptor v : vertices(*mesh_)) {
    const halfedge_descriptor h = halfedge(v, *mesh_);
    if(h == GT::null_halfedge() || vertex_cut[index_(v)]) continue;
    const std::size_t p = face_patch_[index_(face(h, *mesh_))];
    ++wedges[p];
    if(irregular_[index_(v)]) ++patches_[p].singular_inside;
  }
  for(std::size_t p = 0; p < patches_.size(); ++p)
    patches_[p].euler_characteristic = wedges[p] - twice_edges[p] / 2 + long(patches_[p].faces);
}

} // namespace Quad_domains
} // namespace CGAL

#endif
