// The mesh-level search for new separatrices (Sec. 3.3, 3.5, 3.8): from an open port, the
// least-energy chain of edges to each port it can connect to under R1-R4 (DESIGN.md section 2).
//
// A chain is a staircase: F steps along the port's direction, and single S steps to one fixed
// side (monotone drift), each followed by the turn back; it starts and ends with an F step. It
// shares no edge with another separatrix, turns only at vertices no other separatrix passes,
// goes straight through a vertex at most one other separatrix crosses, and never through a
// singular vertex; where slanted crossings are allowed, it may also share an edge with one
// other separatrix as R1' says (internal/Slanted_crossings.h). Continuations end at a port used by a separatrix that the move deletes:
// that separatrix (the path's tag) counts as gone, but only one may (DESIGN.md, first trap).
// On a mesh with boundary a path may also end at a regular boundary vertex: a free end, which
// closes its open port alone, or the free end of the separatrix it deletes.
#ifndef CGAL_QUAD_DOMAINS_INTERNAL_PATH_SEARCH_H
#define CGAL_QUAD_DOMAINS_INTERNAL_PATH_SEARCH_H

#include <CGAL/Quad_domains/internal/Corridor.h>
#include <CGAL/Quad_domains/internal/Staircase_distances.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

namespace CGAL {
namespace Quad_domains {
namespace internal {

// Counters keyed by 64-bit state keys, with open addressing: the tagged states of one search,
// cleared in time proportional to what was used (no allocation once warm).
class State_counter_table
{
public:
  unsigned char& operator[](std::uint64_t key)
  {
    if(2 * (used_.size() + 1) > slots_.size()) grow();
    std::size_t i = slot_of(key);
    if(!slots_[i].used) {
      slots_[i] = Slot{key, 0, true};
      used_.push_back(i);
    }
    return slots_[i].count;
  }
  unsigned char count(std::uint64_t key) const
  {
    if(slots_.empty()) return 0;
    const std::size_t i = slot_of(key);
    return slots_[i].used ? slots_[i].count : 0;
  }
  void clear()
  {
    // A table much larger than the last search needed scatters the next ones over memory:
    // shrink it then (cache misses, not probes, are what a lookup costs).
    std::size_t fit = 1024;
    while(fit < 4 * used_.size()) fit *= 2;
    if(slots_.size() > 8 * fit) {
      slots_.assign(fit, Slot());
    } else {
      for(std::size_t i : used_) slots_[i].used = false;
    }
    used_.clear();
  }

private:
  struct Slot
  {
    std::uint64_t key = 0;
    unsigned char count = 0;
    bool used = false;
  };
  std::size_t slot_of(std::uint64_t key) const
  {
    const std::size_t mask = slots_.size() - 1;
    std::size_t i = std::size_t(mix64(key)) & mask;
    while(slots_[i].used && slots_[i].key != key) i = (i + 1) & mask;
    return i;
  }
  void grow()
  {
    std::vector<Slot> old;
    old.swap(slots_);
    slots_.assign((std::max)(std::size_t(1024), 2 * old.size()), Slot());
    used_.clear();
    for(const Slot& o : old)
      if(o.used) {
        const std::size_t i = slot_of(o.key);
        slots_[i] = o;
        used_.push_back(i);
      }
  }
  std::vector<Slot> slots_;
  std::vector<std::size_t> used_;
};

template <class PolygonMesh>
struct Move_candidate
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename Separatrix_layout<PolygonMesh>::Id Id;

  halfedge_descriptor from; // the open port the new separatrix leaves by
  halfedge_descriptor to;   // the port or free end it enters: its last halfedge is opposite(to)
  Id deleted;               // the separatrix a continuation deletes; none for a closing move
                            // (to the other open port, or to the boundary: `to` a free end)
  std::vector<halfedge_descriptor> path;
  double energy = 0;        // of the new separatrix
};

template <class PolygonMesh>
class Path_search
{
  typedef Separatrix_layout<PolygonMesh> Layout;
  typedef typename Layout::Id Id;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  static constexpr Id none = Layout::none;

public:
  typedef Move_candidate<PolygonMesh> Candidate;

  /// `stairs`: the bounds to share with other searches on the same layout (else its own).
  /// `labels_per_state`: how many times a search state may be settled when the best path to
  /// some target crosses itself badly, so that the next best one is still found (second trap).
  explicit Path_search(const Layout& layout, Staircase_distances<PolygonMesh>* stairs = nullptr,
                       unsigned labels_per_state = 3)
    : layout_(&layout), mesh_(&layout.mesh()),
      own_stairs_(stairs == nullptr ? new Staircase_distances<PolygonMesh>(layout) : nullptr),
      stairs_(stairs == nullptr ? own_stairs_.get() : stairs), labels_per_state_(labels_per_state)
  {}

  /// Appends to `out` the best path from open port `from` to each port it can reach: the other
  /// open port `other_open` (a closing move; pass a null halfedge for none) if the path costs
  /// less than `budget`, and every port of a deletable separatrix s (a continuation) if the
  /// path costs less than E(s) + budget. `budget` is minus the energy change of the cycle so
  /// far, so a move is valid when the cycle stays strictly below its starting energy.
  /// With `corridor` (walked from `from`), only its wall separatrices may be deleted: the fast
  /// enumeration of Sec. 3.5; without, every deletable separatrix is tried (the reference).
  ///
  /// With `wanted` > 0 the search may stop once it has every closing move and the `wanted`
  /// continuations of least change `energy - E(deleted)`, and no continuation it did not find
  /// could come before them: then `complete()` is false, and every continuation of change
  /// below `found_below()` was found. It also drops each path that could only end in moves
  /// changing more than the `wanted` found so far.
  void search(halfedge_descriptor from, halfedge_descriptor other_open, double budget, std::vector<Candidate>& out,
              const Corridor<PolygonMesh>* corridor = nullptr, std::size_t wanted = 0)
  {
    corridor_ = corridor;
    wanted_ = wanted;
    best_changes_.clear();
    found_below_ = std::numeric_limits<double>::infinity();
    // Settling each state once is exact unless a best path was rejected for crossing itself;
    // that is rare, so only then search again with more labels per state.
    const std::size_t size = out.size();
    // Stopping early needs the closing move found apart, by an A* search aimed at its port.
    closing_apart_ = wanted_ > 0 && other_open != halfedge_descriptor() && aim_closing(from, other_open, budget, out);
    run(from, other_open, budget, 1, out);
    if(self_rejections_ > 0) {
      out.resize(size);
      wanted_ = 0;
      closing_apart_ = false;
      found_below_ = std::numeric_limits<double>::infinity();
      run(from, other_open, budget, labels_per_state_, out);
    }
  }

  /// Whether a path may share an edge with another separatrix by R1' (a slanted crossing).
  void allow_slanted_crossings(bool allow) { slanted_ = allow; }

  bool complete() const { return found_below_ == std::numeric_limits<double>::infinity(); }
  double found_below() const { return found_below_; }

  /// From now on, appends to `vertices` (once each) the index of every vertex a search looks
  /// at: what its result depends on, besides the energies of the separatrices met there.
  void record_footprint(std::vector<std::uint32_t>* vertices)
  {
    footprint_ = vertices;
    if(++footprint_stamp_ == 0) {
      seen_at_.assign(seen_at_.size(), 0);
      footprint_stamp_ = 1;
    }
    seen_at_.resize(layout_->indices().vertex_bound(), 0);
  }

private:
  void run(halfedge_descriptor from, halfedge_descriptor other_open, double budget, unsigned labels_per_state,
           std::vector<Candidate>& out)
  {
    current_labels_ = labels_per_state;
    self_rejections_ = 0;
    if(++tag_stamp_ == 0) {
      tag_seen_.assign(tag_seen_.size(), 0);
      tag_stamp_ = 1;
    }
    clear_states();
    settled_tagged_.clear();
    found_.clear();
    boundary_closings_ = 0;
    double max_tag_energy = 0;
    auto widen = [&](Id s) {
      if(taggable(s)) max_tag_energy = (std::max)(max_tag_energy, layout_->separatrix(s).energy);
    };
    if(corridor_ != nullptr)
      for(Id s : corridor_->wall_separatrices()) widen(s);
    else
      for(Id s = 0; s < layout_->number_of_separatrices(); ++s) widen(s);
    untagged_bound_ = budget + max_tag_energy;
    max_tag_energy_ = max_tag_energy;
    budget_ = budget;
    from_ = from;
    other_open_ = other_open;

    start_at(from);
    while(!queue_.empty()) {
      const std::uint32_t top = pop_cheapest();
      const Label label = labels_[top];
      // Every later path costs at least this, so changes at least this minus the largest
      // energy a move can delete: when the wanted moves all change less, stop.
      const bool closings_found = (closing_apart_ && (!layout_->has_border() || boundary_closings_ == max_boundary_closings)) ||
                                  label.cost >= budget_;
      if(wanted_ > 0 && best_changes_.size() == wanted_ && closings_found &&
         label.cost - max_tag_energy_ >= best_changes_.back()) {
        found_below_ = label.cost - max_tag_energy_;
        break;
      }
      if(current_labels_ == 1 && dominated(label)) continue;
      if(label.tag != none && outranked(label.cost + still_needed(label), label.tag)) continue;
      unsigned char& times = settled(label);
      if(times >= current_labels_) continue;
      if(times++ == 0 && label.tag == none) touched_.push_back(state_of(label));
      const vertex_descriptor x = target(label.h, *mesh_);
      if(footprint_ != nullptr) note(x);
      if(layout_->is_singular(x) || layout_->is_on_border(x)) {
        if(label.transverse == 0) accept(top, out);
        continue;
      }
      expand(top);
    }
    if(outranked_ && best_changes_.size() == wanted_)
      found_below_ = (std::min)(found_below_, std::nextafter(best_changes_.back(), std::numeric_limits<double>::infinity()));
  }

  // Labels, queue and the untagged table emptied, in time proportional to what was used.
  void clear_states()
  {
    labels_.clear();
    for(std::size_t i : touched_) settled_untagged_[i] = 0;
    touched_.clear();
    settled_untagged_.resize(6 * layout_->indices().halfedge_bound(), 0);
    queue_.clear(); // keeps its memory from search to search
  }

  void start_at(halfedge_descriptor from)
  {
    if(footprint_ != nullptr) note(source(from, *mesh_));
    outranked_ = false;
    push(Label{layout_->cost_along(from), from, std::uint32_t(-1), none, 0, 0});
  }

  std::uint32_t pop_cheapest()
  {
    std::pop_heap(queue_.begin(), queue_.end(), std::greater<Entry>());
    const std::uint32_t top = label_of(queue_.back());
    queue_.pop_back();
    return top;
  }

  // The closing move alone: an A* search for the cheapest path to `other_open` that overlaps
  // no separatrix. Returns false when its best path crossed itself (then the full search decides).
  bool aim_closing(halfedge_descriptor from, halfedge_descriptor other_open, double budget, std::vector<Candidate>& out)
  {
    from_ = from;
    other_open_ = other_open;
    budget_ = untagged_bound_ = budget;
    to_go_ = stairs_->into(other_open, budget);
    aiming_ = true;
    current_labels_ = 1;
    clear_states();
    const halfedge_descriptor end = opposite(other_open, *mesh_);
    bool decided = true;
    start_at(from);
    while(!queue_.empty()) {
      const std::uint32_t top = pop_cheapest();
      const Label label = labels_[top];
      unsigned char& times = settled_untagged_[state_of(label)];
      if(times >= 1) continue;
      times = 1;
      touched_.push_back(state_of(label));
      const vertex_descriptor x = target(label.h, *mesh_);
      if(footprint_ != nullptr) note(x);
      if(label.h == end && label.transverse == 0) {
        std::vector<halfedge_descriptor> path;
        for(std::uint32_t i = top; i != std::uint32_t(-1); i = labels_[i].parent) path.push_back(labels_[i].h);
        std::reverse(path.begin(), path.end());
        if(consistent_with_itself(path, none))
          out.push_back(Candidate{from, other_open, none, std::move(path), label.cost});
        else
          decided = false;
        break;
      }
      if(layout_->is_singular(x) || layout_->is_on_border(x)) continue;
      expand(top);
    }
    aiming_ = false;
    return decided;
  }

  void note(vertex_descriptor v)
  {
    const std::size_t i = layout_->indices()(v);
    if(seen_at_[i] != footprint_stamp_) {
      seen_at_[i] = footprint_stamp_;
      footprint_->push_back(std::uint32_t(i));
    }
  }

  struct Label
  {
    double cost;
    halfedge_descriptor h;  // last halfedge of the path
    std::uint32_t parent;   // label index, -1 at the start
    Id tag;                 // the one separatrix the path may overlap (deleted by the move)
    unsigned char transverse; // 1 if h is an S step
    unsigned char side;       // 0: no drift yet, 1: left, 2: right
  };
  // (cost, label index) as one integer where the compiler has one, so that the heap compares
  // once: the bits of a non-negative double order like the double.
#ifdef __SIZEOF_INT128__
  __extension__ typedef unsigned __int128 Entry;
  static Entry entry(double cost, std::uint32_t label)
  {
    std::uint64_t bits;
    std::memcpy(&bits, &cost, sizeof bits);
    return (Entry(bits) << 32) | label;
  }
  static std::uint32_t label_of(Entry e) { return std::uint32_t(e); }
#else
  typedef std::pair<double, std::uint32_t> Entry;
  static Entry entry(double cost, std::uint32_t label) { return Entry(cost, label); }
  static std::uint32_t label_of(const Entry& e) { return e.second; }
#endif

  std::size_t state_of(const Label& l) const { return staircase_state(layout_->indices()(l.h), l.transverse, l.side); }

  // A lower bound on the energy a tagged path still needs: to the nearer port of its tag.
  double still_needed(const Label& l)
  {
    if(tag_seen_.size() <= l.tag) {
      tag_seen_.resize(l.tag + 1, 0);
      tag_tables_.resize(l.tag + 1);
    }
    std::array<const Bound*, 2>& t = tag_tables_[l.tag];
    if(tag_seen_[l.tag] != tag_stamp_) {
      // Exact as far as a valid move can go: beyond, every path is dropped anyway.
      const double radius = layout_->separatrix(l.tag).energy + budget_;
      tag_seen_[l.tag] = tag_stamp_;
      t = {stairs_->into(layout_->first_port(l.tag), radius), stairs_->into(layout_->last_port(l.tag), radius)};
    }
    const std::size_t i = state_of(l);
    return (std::min)(t[0] == nullptr ? 0.f : t[0][i].load(std::memory_order_relaxed),
                      t[1] == nullptr ? 0.f : t[1][i].load(std::memory_order_relaxed));
  }

  // Whether a path of tag `tag` that costs at least `least` in the end could only make a
  // continuation changing more than each of the wanted ones found so far.
  bool outranked(double least, Id tag)
  {
    if(wanted_ == 0 || best_changes_.size() < wanted_ || !(least - layout_->separatrix(tag).energy > best_changes_.back()))
      return false;
    outranked_ = true;
    return true;
  }

  // How many times the state of `l` was settled: a flat table for untagged states (most of
  // them), a hash table for tagged ones.
  unsigned char& settled(const Label& l)
  {
    if(l.tag == none) return settled_untagged_[state_of(l)];
    return settled_tagged_[(std::uint64_t(l.tag) << 35) ^ state_of(l)];
  }

  // A tagged label is dominated by an untagged one settled before it (so no more expensive)
  // at the same state: that one can do all this one can, taking the same tag at the same conflict.
  bool dominated(const Label& l) const { return l.tag != none && settled_untagged_[state_of(l)] > 0; }

  // Whether a path may take `s` as its tag: a live separatrix a move may delete, on the
  // corridor's walls when there is one.
  bool taggable(Id s) const
  {
    return layout_->separatrix(s).alive && !layout_->separatrix(s).frozen && (corridor_ == nullptr || corridor_->on_wall(s));
  }

  void push(const Label& l)
  {
    if(aiming_) {
      if(l.tag != none || settled_untagged_[state_of(l)] > 0) return;
      const double priority = l.cost + (to_go_ == nullptr ? 0.0 : double(to_go_[state_of(l)].load(std::memory_order_relaxed)));
      if(!(priority < budget_)) return;
      labels_.push_back(l);
      queue_.push_back(entry(priority, std::uint32_t(labels_.size() - 1)));
      std::push_heap(queue_.begin(), queue_.end(), std::greater<Entry>());
      return;
    }
    if(l.tag == none) {
      if(!(l.cost < untagged_bound_) || settled_untagged_[state_of(l)] >= current_labels_) return;
    } else {
      const double least = l.cost + still_needed(l);
      if(!(least < layout_->separatrix(l.tag).energy + budget_) || outranked(least, l.tag)) return;
    }
    if(current_labels_ == 1 && dominated(l)) return;
    labels_.push_back(l);
    queue_.push_back(entry(l.cost, std::uint32_t(labels_.size() - 1)));
    std::push_heap(queue_.begin(), queue_.end(), std::greater<Entry>());
  }

  void expand(std::uint32_t li)
  {
    const Label l = labels_[li];
    for_each_staircase_step(*layout_, l.h, l.transverse, l.side, [&](halfedge_descriptor out, bool straight, unsigned transverse, unsigned side) {
      Id tags[2];
      const int n = successor_tags(l.h, out, straight, l.transverse != 0, transverse != 0, l.tag, tags);
      if(n == 0) return;
      const double cost = l.cost + (transverse ? layout_->cost_across(out) : layout_->cost_along(out));
      for(int i = 0; i < n; ++i) push(Label{cost, out, li, tags[i], (unsigned char)transverse, (unsigned char)side});
    });
  }

  // Which tags a step from `in` to `out` at vertex target(in) can carry: 0 when the step
  // breaks R1-R3 whatever is deleted, else the tag after it (two choices when the step goes
  // straight through a crossing: either of its separatrices may be the deleted one). With
  // slanted crossings allowed, a step may also share its edge with one separatrix by R1'.
  int successor_tags(halfedge_descriptor in, halfedge_descriptor out, bool straight, bool in_transverse,
                     bool out_transverse, Id tag, Id tags[2]) const
  {
    Id must = none;
    auto need_gone = [&](Id s) {
      if(s == tag) return true;
      if(tag != none) return false;
      if(must == none) {
        if(!taggable(s)) return false;
        must = s;
      }
      return must == s;
    };
    const vertex_descriptor w = target(in, *mesh_);
    // The separatrices sharing an edge with the path by R1' at w: along `in` (laid before),
    // along `out` (if this step may share it).
    const Id shared_in = slanted_ ? shared_by_r1(in, tag) : none;
    const Id shared_out = slanted_ ? slanted_step(in, out, straight, out_transverse, tag) : none;
    if(shared_in != none && !in_transverse && !straight) return 0; // straight through both ends
    const Id owner = layout_->edge_owner(out), second = slanted_ ? layout_->second_owner(out) : none; // none without R1'
    for(Id o : {owner, second})
      if(o != none && o != shared_out && !need_gone(o)) return 0;
    const auto& p = layout_->passages(w);
    const std::size_t n = layout_->passage_count(w);
    for(std::size_t i = 0; i < n; ++i) {
      const Id x = p[i].separatrix;
      if(x == shared_in || x == shared_out) continue;
      if((!straight || !p[i].straight) && !need_gone(x)) return 0;
    }
    const Id chosen = tag != none ? tag : must;
    if(straight && n == 2 && p[0].separatrix != chosen && p[1].separatrix != chosen) {
      // A crossing already: going straight through it needs one of its two separatrices gone.
      if(chosen != none) return 0;
      int k = 0;
      for(Id s : {p[0].separatrix, p[1].separatrix})
        if(taggable(s) && (k == 0 || tags[0] != s)) tags[k++] = s;
      return k;
    }
    tags[0] = chosen;
    return 1;
  }

  // The separatrix other than `tag` on the edge of `h`, if the path's step `h` shares it by R1'
  // (the only way a step not deleting it can): `none` otherwise.
  Id shared_by_r1(halfedge_descriptor h, Id tag) const
  {
    const Id a = layout_->edge_owner(h), b = layout_->second_owner(h);
    if(b != none) return a == tag ? b : b == tag ? a : none;
    return a == tag ? none : a;
  }

  // The separatrix that the step from `in` to `out` shares its edge with by R1', or `none`:
  // the path turns onto an S step along which another separatrix goes straight, or goes
  // straight along another's S step; either way, that one is the only other passage at both
  // ends of the edge (the tag counts as gone).
  Id slanted_step(halfedge_descriptor in, halfedge_descriptor out, bool straight, bool out_transverse, Id tag) const
  {
    if(is_border_edge(out, *mesh_)) return none;
    const Id x = shared_by_r1(out, tag);
    if(x == none) return none;
    const bool x_turns_here = layout_->turning_owner(out) == x;
    if(out_transverse ? (straight || x_turns_here) : (!straight || !x_turns_here)) return none;
    for(vertex_descriptor v : {target(in, *mesh_), target(out, *mesh_)}) {
      const auto& p = layout_->passages(v);
      std::size_t others = 0;
      bool x_here = false, x_straight = false;
      for(std::size_t i = 0; i < layout_->passage_count(v); ++i) {
        if(p[i].separatrix == tag) continue;
        if(p[i].separatrix != x) {
          ++others;
        } else {
          x_here = true;
          x_straight = p[i].straight;
        }
      }
      if(others > 0 || !x_here || x_straight == x_turns_here) return none;
    }
    return x;
  }

  void accept(std::uint32_t li, std::vector<Candidate>& out)
  {
    const Label& l = labels_[li];
    const halfedge_descriptor port = opposite(l.h, *mesh_);
    Id deleted = none;
    if(l.tag == none) {
      if(layout_->is_free_end(port)) {
        // Ending on the boundary closes this port alone: the cheapest few, under the budget.
        if(!(l.cost < budget_) || boundary_closings_ == max_boundary_closings) return;
      } else if(port != other_open_ || closing_apart_) {
        return;
      }
    } else {
      if(layout_->port_owner(port) != l.tag) return;
      deleted = l.tag;
    }
    if(std::find(found_.begin(), found_.end(), port) != found_.end()) return;
    std::vector<halfedge_descriptor> path;
    for(std::uint32_t i = li; i != std::uint32_t(-1); i = labels_[i].parent) path.push_back(labels_[i].h);
    std::reverse(path.begin(), path.end());
    if(!consistent_with_itself(path, deleted)) {
      ++self_rejections_;
      return;
    }
    found_.push_back(port);
    if(deleted == none && layout_->is_free_end(port)) ++boundary_closings_;
    out.push_back(Candidate{from_, port, deleted, std::move(path), l.cost});
    if(deleted != none && wanted_ > 0) {
      best_changes_.insert(std::upper_bound(best_changes_.begin(), best_changes_.end(), l.cost - layout_->separatrix(deleted).energy),
                           l.cost - layout_->separatrix(deleted).energy);
      if(best_changes_.size() > wanted_) best_changes_.pop_back();
    }
  }

  // The search checks each step against the other separatrices only; here the path is checked
  // against itself: no edge twice, and a vertex it passes twice is a clean crossing of two of
  // its own straight passages, with no other separatrix there (DESIGN.md, second trap).
  bool consistent_with_itself(const std::vector<halfedge_descriptor>& path, Id deleted)
  {
    visits_.clear();
    edges_.clear();
    for(std::size_t i = 0; i < path.size(); ++i) {
      const std::size_t e = (std::min)(layout_->indices()(path[i]), layout_->indices()(opposite(path[i], *mesh_)));
      edges_.push_back(e);
      if(i + 1 < path.size())
        visits_.emplace_back(layout_->indices()(target(path[i], *mesh_)), path[i + 1] == layout_->straight(path[i]));
    }
    std::sort(edges_.begin(), edges_.end());
    if(std::adjacent_find(edges_.begin(), edges_.end()) != edges_.end()) return false;
    std::vector<std::pair<std::size_t, bool>>& sorted = visits_;
    std::sort(sorted.begin(), sorted.end());
    for(std::size_t i = 0; i + 1 < sorted.size(); ++i) {
      if(sorted[i].first != sorted[i + 1].first) continue;
      if(i + 2 < sorted.size() && sorted[i + 2].first == sorted[i].first) return false; // three passages
      if(!sorted[i].second || !sorted[i + 1].second) return false;                       // a turn shared
      const vertex_descriptor w = target(path[index_of_visit(sorted[i].first, path)], *mesh_);
      const auto& p = layout_->passages(w);
      for(std::size_t j = 0; j < layout_->passage_count(w); ++j)
        if(p[j].separatrix != deleted) return false;
    }
    return true;
  }

  std::size_t index_of_visit(std::size_t vertex_index, const std::vector<halfedge_descriptor>& path) const
  {
    for(std::size_t i = 0; i < path.size(); ++i)
      if(layout_->indices()(target(path[i], *mesh_)) == vertex_index) return i;
    return 0;
  }

  const Layout* layout_;
  const PolygonMesh* mesh_;
  std::unique_ptr<Staircase_distances<PolygonMesh>> own_stairs_;
  Staircase_distances<PolygonMesh>* stairs_;
  bool slanted_ = false;
  bool aiming_ = false, closing_apart_ = false; // in aim_closing(); the closing move found by it
  typedef typename Staircase_distances<PolygonMesh>::Bound Bound;
  const Bound* to_go_ = nullptr;
  bool outranked_ = false; // a path was dropped as outranked by the wanted moves found
  std::vector<std::array<const Bound*, 2>> tag_tables_; // per tag, the bounds to its two ports
  std::vector<unsigned> tag_seen_;                      // per tag, the run that set them
  unsigned tag_stamp_ = 0;
  const Corridor<PolygonMesh>* corridor_ = nullptr;
  std::vector<std::uint32_t>* footprint_ = nullptr;
  std::vector<unsigned> seen_at_;
  unsigned footprint_stamp_ = 0;
  unsigned labels_per_state_, current_labels_ = 1;
  std::size_t self_rejections_ = 0;
  // Paths from a port to the boundary kept per search, the cheapest first: each ends the
  // port's part of the cycle, so a few suffice, and the boundary may be long.
  static constexpr std::size_t max_boundary_closings = 4;
  std::size_t boundary_closings_ = 0;
  double untagged_bound_ = 0, budget_ = 0, max_tag_energy_ = 0;
  std::size_t wanted_ = 0;
  std::vector<double> best_changes_; // the least changes of continuations found, at most wanted_
  double found_below_ = 0;
  halfedge_descriptor from_, other_open_;
  std::vector<Label> labels_;
  std::vector<unsigned char> settled_untagged_;
  std::vector<std::size_t> touched_;
  State_counter_table settled_tagged_;
  std::vector<halfedge_descriptor> found_; // targets already given their best path
  std::vector<Entry> queue_; // a binary heap, cheapest first
  std::vector<std::pair<std::size_t, bool>> visits_;
  std::vector<std::size_t> edges_;
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
