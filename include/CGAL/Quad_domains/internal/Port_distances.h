// Lower bounds of the energy of any chain of edges from a vertex to a singular vertex: the
// length of the shortest mesh path when each edge costs the least it can cost as a step of a
// separatrix (F or S, either way). The path search uses them as the A* heuristic of the search
// for a closing move, aimed at the other open port. Computed lazily, once per singular vertex,
// within a memory cap.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_PORT_DISTANCES_H
#define CGAL_QUAD_DOMAINS_INTERNAL_PORT_DISTANCES_H

#include <CGAL/Quad_domains/Separatrix_energy.h>
#include <CGAL/Quad_domains/internal/Mesh_indices.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

template <class PolygonMesh>
class Port_distances
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;

public:
  /// `max_entries`: at most this many distances are kept (4 bytes each); past the cap a
  /// vertex gets no bound (0), which only makes searches slower, never different.
  Port_distances(const PolygonMesh& mesh, const Mesh_indices<PolygonMesh>& index,
                 const Separatrix_energy<PolygonMesh>& energy, std::size_t max_entries = std::size_t(1) << 26)
    : mesh_(&mesh), index_(&index), tables_(index.vertex_bound()),
      max_tables_(max_entries / (std::max<std::size_t>)(index.vertex_bound(), 1))
  {
    least_.assign(index.halfedge_bound(), 0);
    for(halfedge_descriptor h : halfedges(mesh))
      least_[index(h)] = (std::min)(energy.cost_along(h), energy.cost_across(h));
    for(halfedge_descriptor h : halfedges(mesh)) // an edge costs the same least either way
      least_[index(h)] = (std::min)(least_[index(h)], least_[index(opposite(h, mesh))]);
  }

  /// The bounds to `v`, by vertex index, or null past the memory cap.
  const std::vector<float>* to(vertex_descriptor v)
  {
    std::unique_ptr<std::vector<float>>& t = tables_[(*index_)(v)];
    if(t == nullptr) {
      if(computed_ >= max_tables_) return nullptr;
      ++computed_;
      t.reset(new std::vector<float>(shortest_from(v)));
    }
    return t.get();
  }

private:
  // Dijkstra over the mesh's vertices, rounded down to float so that they stay lower bounds.
  std::vector<float> shortest_from(vertex_descriptor source_vertex) const
  {
    std::vector<double> d(index_->vertex_bound(), std::numeric_limits<double>::infinity());
    std::vector<vertex_descriptor> by_index(index_->vertex_bound());
    for(vertex_descriptor v : vertices(*mesh_)) by_index[(*index_)(v)] = v;
    typedef std::pair<double, std::size_t> Entry;
    std::vector<Entry> heap{Entry(0.0, (*index_)(source_vertex))};
    d[(*index_)(source_vertex)] = 0;
    while(!heap.empty()) {
      std::pop_heap(heap.begin(), heap.end(), std::greater<Entry>());
      const Entry top = heap.back();
      heap.pop_back();
      if(top.first > d[top.second]) continue;
      for(halfedge_descriptor h : CGAL::halfedges_around_source(by_index[top.second], *mesh_)) {
        const std::size_t w = (*index_)(target(h, *mesh_));
        const double c = top.first + least_[(*index_)(h)];
        if(c < d[w]) {
          d[w] = c;
          heap.emplace_back(c, w);
          std::push_heap(heap.begin(), heap.end(), std::greater<Entry>());
        }
      }
    }
    std::vector<float> out(d.size(), std::numeric_limits<float>::max()); // unreachable
    for(std::size_t i = 0; i < d.size(); ++i) {
      if(!std::isfinite(d[i])) continue;
      const double bound = d[i] * (1 - 1e-9); // sums taken in another order may come out lower
      float f = float(bound);
      if(double(f) > bound) f = std::nextafter(f, 0.0f);
      out[i] = f;
    }
    return out;
  }

  const PolygonMesh* mesh_;
  const Mesh_indices<PolygonMesh>* index_;
  std::vector<double> least_;
  std::vector<std::unique_ptr<std::vector<float>>> tables_;
  std::size_t max_tables_, computed_ = 0;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
