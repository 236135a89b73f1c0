// The steps of a new separatrix (DESIGN.md section 2) as a graph of search states, and exact
// lower bounds on the energy a path still needs to reach a port: the cheapest staircase into
// that port when no other separatrix is in the way. The path search prunes with them every
// path that could no longer make a move it wants, and aims its search for the closing move.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_STAIRCASE_DISTANCES_H
#define CGAL_QUAD_DOMAINS_INTERNAL_STAIRCASE_DISTANCES_H

#include <CGAL/Quad_domains/internal/Separatrix_layout.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

/// The state of a path in the search: its last halfedge `h`, whether that was an S step
/// (`transverse`), and the side of its drift (`side`: 0 none yet, 1 left, 2 right; R1).
/// Its index among all states is 6 * index(h) + 3 * transverse + side.
inline std::size_t staircase_state(std::size_t halfedge_index, unsigned transverse, unsigned side)
{
  return 6 * halfedge_index + 3 * transverse + side;
}

/// Calls `f(out, straight, transverse, side)` for each step a path in state (h, transverse,
/// side) may take at target(h), a regular interior vertex: after an S step the turn back to
/// the reference direction; else straight on (F), or an S step to the side of the drift.
template <class Layout, class F>
void for_each_staircase_step(const Layout& layout, typename Layout::halfedge_descriptor h, unsigned transverse,
                             unsigned side, const F& f)
{
  if(transverse) {
    f(side == 1 ? layout.right_turn(h) : layout.left_turn(h), false, 0u, side);
  } else {
    f(layout.straight(h), true, 0u, side);
    if(side != 2) f(layout.left_turn(h), false, 1u, 1u);
    if(side != 1) f(layout.right_turn(h), false, 1u, 2u);
  }
}

/// The inverse: calls `f(h, transverse, side)` for each state whose step leads to state
/// (o, transverse, side), source(o) being a regular interior vertex. A turn one way, walked
/// backwards, is a turn the other way.
template <class Layout, class F>
void for_each_staircase_predecessor(const Layout& layout, typename Layout::halfedge_descriptor o, unsigned transverse,
                                    unsigned side, const F& f)
{
  const auto& mesh = layout.mesh();
  const auto back = opposite(o, mesh);
  if(transverse) {
    const auto h = opposite(side == 1 ? layout.right_turn(back) : layout.left_turn(back), mesh);
    f(h, 0u, 0u);
    f(h, 0u, side);
  } else {
    f(opposite(layout.straight(back), mesh), 0u, side);
    if(side == 1) f(opposite(layout.left_turn(back), mesh), 1u, 1u);
    if(side == 2) f(opposite(layout.right_turn(back), mesh), 1u, 2u);
  }
}

template <class PolygonMesh>
class Staircase_distances
{
  typedef Separatrix_layout<PolygonMesh> Layout;
  typedef typename Layout::halfedge_descriptor halfedge_descriptor;
  typedef typename Layout::vertex_descriptor vertex_descriptor;

public:
  typedef std::atomic<float> Bound;

  /// `max_entries`: at most this many bounds are kept (4 bytes each). When the tables of all
  /// ports would not fit, there are none: searches are slower then, with the same moves and
  /// energies (among paths of equal energy another may be found first).
  explicit Staircase_distances(const Layout& layout, std::size_t max_entries = std::size_t(1) << 26)
    : layout_(&layout), states_(6 * layout.indices().halfedge_bound()), tables_(layout.indices().halfedge_bound())
  {
    for(auto& t : tables_) t.store(nullptr, std::memory_order_relaxed);
    std::size_t ports = 0;
    for(vertex_descriptor v : vertices(layout.mesh()))
      if(layout.is_singular(v)) ports += degree(v, layout.mesh());
      else if(layout.is_on_border(v)) ++ports; // a free end, into which a deleted separatrix may be reached
    enabled_ = states_ < (std::size_t(1) << 32) && ports * states_ <= max_entries;
    if(enabled_) build_graph();
  }

  ~Staircase_distances()
  {
    for(auto& t : tables_) delete t.load(std::memory_order_relaxed);
  }

  Staircase_distances(const Staircase_distances&) = delete;
  Staircase_distances& operator=(const Staircase_distances&) = delete;

  /// Per state, a lower bound on the energy of the steps still needed to enter the singular
  /// vertex by port `port`, or the free end `port` (its last halfedge opposite(port), an F step): the cheapest such
  /// staircase on the bare mesh, exact where it is below `radius`; elsewhere the bound is at
  /// least `radius`. So a search that only asks whether a path can arrive under `radius`
  /// decides the same as with the whole table. Null when there are no tables. Safe to call
  /// from several threads: each table grows, once, as far as its callers need.
  const Bound* into(halfedge_descriptor port, double radius)
  {
    if(!enabled_) return nullptr;
    Table* t = table(port);
    if(t->exact_below.load(std::memory_order_acquire) < radius) {
      std::lock_guard<std::mutex> lock(t->mutex);
      grow(*t, radius);
    }
    return t->bound.data();
  }

private:
  struct Entry
  {
    float distance;
    std::uint32_t state;
  };

  // One port's backward Dijkstra, resumable: the bounds so far (final below `exact_below`,
  // upper estimates or the float maximum above it), and its queue: a ring of buckets as wide
  // as the cheapest step (Dinitz), so that a step from the bucket being emptied lands in a
  // later one and each bucket is emptied in any order; a state improved again is taken again.
  struct Table
  {
    std::vector<Bound> bound;
    std::vector<std::vector<Entry>> ring;
    std::size_t next_bucket = 0, queued = 0;
    std::atomic<double> exact_below{0.0};
    std::mutex mutex; // guards the growth
  };

  Table* table(halfedge_descriptor port)
  {
    std::atomic<Table*>& slot = tables_[layout_->indices()(port)];
    Table* t = slot.load(std::memory_order_acquire);
    if(t != nullptr) return t;
    std::lock_guard<std::mutex> lock(create_mutex_);
    t = slot.load(std::memory_order_relaxed);
    if(t == nullptr) {
      t = new Table;
      t->bound = std::vector<Bound>(states_);
      for(Bound& b : t->bound) b.store(std::numeric_limits<float>::max(), std::memory_order_relaxed); // not reached yet
      t->ring.resize(buckets_count_);
      const std::size_t last = layout_->indices()(opposite(port, layout_->mesh()));
      for(unsigned side = 0; side < 3; ++side) reach(*t, std::uint32_t(staircase_state(last, 0, side)), 0.f);
      slot.store(t, std::memory_order_release);
    }
    return t;
  }

  void reach(Table& t, std::uint32_t state, float d)
  {
    if(!(d < t.bound[state].load(std::memory_order_relaxed))) return;
    t.bound[state].store(d, std::memory_order_relaxed);
    t.ring[std::size_t(double(d) / width_) % t.ring.size()].push_back(Entry{d, state});
    ++t.queued;
  }

  void grow(Table& t, double radius)
  {
    while(t.queued > 0 && double(t.next_bucket) * width_ < radius) {
      std::vector<Entry>& bucket = t.ring[t.next_bucket % t.ring.size()];
      for(std::size_t i = 0; i < bucket.size(); ++i) {
        const Entry top = bucket[i];
        --t.queued;
        if(top.distance > t.bound[top.state].load(std::memory_order_relaxed)) continue;
        // Rounded down, so that the sums stay lower bounds.
        const double exact = double(top.distance) + double(step_[top.state]);
        float d = float(exact);
        if(double(d) > exact) d = std::nextafter(d, 0.0f);
        for(std::uint32_t j = first_[top.state]; j < first_[top.state + 1]; ++j) reach(t, predecessors_[j], d);
      }
      bucket.clear();
      ++t.next_bucket;
    }
    if(t.queued == 0) {
      std::vector<std::vector<Entry>>().swap(t.ring);
      t.exact_below.store(std::numeric_limits<double>::infinity(), std::memory_order_release);
    } else {
      t.exact_below.store(double(t.next_bucket) * width_, std::memory_order_release);
    }
  }

  // The state graph backwards, once: per state the states whose step leads to it, and the
  // energy of that step rounded down.
  void build_graph()
  {
    const PolygonMesh& mesh = layout_->mesh();
    const auto& index = layout_->indices();
    step_.assign(states_, 0.f);
    first_.assign(states_ + 1, 0);
    std::vector<halfedge_descriptor> by_index(index.halfedge_bound());
    for(halfedge_descriptor h : halfedges(mesh)) by_index[index(h)] = h;
    auto for_each_predecessor = [&](std::size_t state, const auto& f) {
      const halfedge_descriptor o = by_index[state / 6];
      const unsigned transverse = unsigned(state % 6) / 3, side = unsigned(state % 3);
      if(o == halfedge_descriptor() || (transverse == 1 && side == 0)) return;
      const vertex_descriptor x = source(o, mesh);
      if(layout_->is_singular(x) || layout_->is_on_border(x)) return; // no path goes on from there
      for_each_staircase_predecessor(*layout_, o, transverse, side,
                                     [&](halfedge_descriptor h, unsigned t, unsigned s) { f(staircase_state(index(h), t, s)); });
    };
    for(std::size_t state = 0; state < states_; ++state) {
      const halfedge_descriptor o = by_index[state / 6];
      if(o != halfedge_descriptor()) {
        const double c = (state % 6) / 3 ? layout_->cost_across(o) : layout_->cost_along(o);
        float f = float(c);
        if(double(f) > c) f = std::nextafter(f, 0.0f);
        step_[state] = f;
      }
      for_each_predecessor(state, [&](std::size_t) { ++first_[state + 1]; });
    }
    for(std::size_t state = 0; state < states_; ++state) first_[state + 1] += first_[state];
    predecessors_.resize(first_[states_]);
    std::vector<std::uint32_t> fill(first_.begin(), first_.end() - 1);
    for(std::size_t state = 0; state < states_; ++state)
      for_each_predecessor(state, [&](std::size_t p) { predecessors_[fill[state]++] = std::uint32_t(p); });
    // Buckets as wide as the cheapest step, enough of them that no step wraps around the ring
    // (at most 4096: a mesh with a far shorter edge gets wider buckets, and more retakes).
    float cheapest = std::numeric_limits<float>::max(), dearest = 0;
    for(std::size_t state = 0; state < states_; ++state)
      if(first_[state + 1] > first_[state]) {
        cheapest = (std::min)(cheapest, step_[state]);
        dearest = (std::max)(dearest, step_[state]);
      }
    width_ = (std::max)(double(cheapest), double(dearest) / 4096);
    if(!(width_ > 0)) width_ = 1;
    buckets_count_ = std::size_t(double(dearest) / width_) + 2;
  }

  const Layout* layout_;
  std::size_t states_;
  std::vector<std::atomic<Table*>> tables_; // per port halfedge
  std::mutex create_mutex_;
  bool enabled_ = false;
  // The state graph backwards, and the width and number of the queue's buckets.
  std::vector<float> step_;
  std::vector<std::uint32_t> first_, predecessors_;
  double width_ = 1;
  std::size_t buckets_count_ = 2;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
