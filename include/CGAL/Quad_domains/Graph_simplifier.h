// Simplification of the separatrix graph by cycles of moves (Sec. 3.3-3.7).
#ifndef CGAL_QUAD_DOMAINS_GRAPH_SIMPLIFIER_H
#define CGAL_QUAD_DOMAINS_GRAPH_SIMPLIFIER_H

#include <CGAL/Quad_domains/Separatrix_energy.h>
#include <CGAL/Quad_domains/internal/Corridor.h>
#include <CGAL/Quad_domains/internal/Path_search.h>
#include <CGAL/Quad_domains/internal/Separatrix_layout.h>
#include <CGAL/Quad_domains/internal/Side_class_spread.h>
#include <CGAL/Quad_domains/internal/Worker_thread.h>
#include <CGAL/Quad_domains/internal/trace_separatrices.h>
#include <CGAL/Quad_domains/parameters.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <thread>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Quad_domains {

/// The budget that ended a simplification, if any.
enum class Budget
{
  none,      ///< the search ran to its end
  max_moves, ///< the `max_moves` named parameter
  time_limit ///< the `time_limit` named parameter
};

/// What a simplification did.
struct Simplification_statistics
{
  std::size_t cycles = 0;         ///< successful cycles (each lowers the energy)
  std::size_t failed_openings = 0; ///< opening moves whose search found no closed cycle
  std::size_t openings_not_retried = 0; ///< failed before, nothing changed around them since
  std::size_t moves = 0;          ///< moves performed, including those rolled back
  std::size_t rollbacks = 0;      ///< moves undone by the depth-first search (Sec. 3.6)
  std::size_t path_searches = 0;  ///< mesh-level searches for new separatrices
  std::size_t open_corridors = 0; ///< searches whose corridor could not be walked (every separatrix tried)
  std::size_t rejected_as_seen = 0; ///< moves rejected by the configuration table
  std::size_t cycle_budget_hits = 0; ///< searches cut by the per-cycle budget
  /// Times the first scan found no cycle while some search was cut by the per-cycle budget,
  /// which was then doubled for the whole run (to 8 times `moves_per_cycle` at most).
  std::size_t budget_doublings = 0;
  std::size_t spread_rejections = 0; ///< closed cycles refused by `max_class_spread`
  /// The bound on side-class spreads in input edges (`side_edge_counts()`) with a finite
  /// `max_class_spread`: the larger of it and the input layout's largest spread (1 on a mesh's
  /// own grid); infinity without.
  double class_spread_bound = std::numeric_limits<double>::infinity();
  bool budget_exhausted = false;  ///< `max_moves` or `time_limit` ended the run
  Budget exhausted_budget = Budget::none; ///< which of them did
  /// Total energy `k * drift + extension` of the separatrices before the run, in mean edge lengths.
  double energy_before = 0, energy_after = 0; ///< the same after the run
  /// Total drift of the separatrices before the run, in mean edge lengths.
  double drift_before = 0, drift_after = 0;   ///< the same after the run
  double seconds = 0;             ///< wall-clock time of the run
};

/// The state handed to a `cycle_visitor` after each successful cycle, and to `progress` after
/// each successful cycle and each opening move that led nowhere.
struct Cycle_report
{
  std::size_t cycle;            ///< successful cycles so far
  double energy;                ///< total energy `k * drift + extension` of the current separatrices off the boundary
  std::size_t separatrices;     ///< number of current separatrices off the boundary
  std::size_t crossings;        ///< crossings of the current separatrices: vertices with two straight passages, and slanted crossings (edges with two)
  std::size_t patches; ///< from the crossings X and free ends B: P - X - B/2 stays as it is (Euler)
  double seconds;      ///< since the simplification started
  std::size_t openings_tried = 0; ///< in the current scan of opening moves
  std::size_t openings = 0;       ///< in that scan
};

namespace internal {

template <class PolygonMesh>
class Graph_simplifier
{
  typedef Separatrix_layout<PolygonMesh> Layout;
  typedef typename Layout::Id Id;
  typedef typename Layout::Chain Chain;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef Move_candidate<PolygonMesh> Candidate;
  static constexpr Id none = Layout::none;
  // Energies are sums of many edge terms; a change below this is no change (Sec. 3.4: strictly negative).
  static constexpr double energy_tolerance = 1e-7;
  static constexpr std::size_t first_moves = 3; // continuations the first searches of a step look for
  static constexpr std::size_t max_budget_doublings = 3; // the per-cycle budget grows to 8 times at most

public:
  struct Settings
  {
    std::size_t moves_per_cycle = 200;
    double max_class_spread = std::numeric_limits<double>::infinity();
    bool slanted_crossings = false; // R1'
    std::size_t max_moves = std::numeric_limits<std::size_t>::max();
    double time_limit = std::numeric_limits<double>::infinity();
    Opening_scan opening_scan = Opening_scan::restart;
    Configuration_memory memory = Configuration_memory::whole_run;
    Candidate_enumeration enumeration = Candidate_enumeration::corridors;
    bool retry_unchanged_openings = false;
    unsigned threads = std::thread::hardware_concurrency() > 1 ? 2 : 1; // searches run side by side
    std::function<void(const std::vector<Chain>&, const Cycle_report&)> cycle_visitor;
    std::function<void(const Cycle_report&)> progress;
    long patch_offset = 0; // 2P - 2X - B of the input graph (B: free ends), for the reports
  };

  Graph_simplifier(Layout& layout, const Settings& settings)
    : layout_(layout), stairs_(layout), ports_{Port_enumeration(layout, stairs_), Port_enumeration(layout, stairs_)},
      settings_(settings)
  {
    if(settings_.threads > 1) worker_.reset(new Worker_thread());
    for(Port_enumeration& p : ports_) p.search.allow_slanted_crossings(settings_.slanted_crossings);
  }

  Simplification_statistics run()
  {
    const auto start = std::chrono::steady_clock::now();
    start_ = start;
    stats_ = Simplification_statistics();
    stats_.energy_before = layout_.total_measure().energy(layout_.energy_model().k());
    stats_.drift_before = layout_.total_measure().drift;
    bare_loops_at_start_ = layout_.bare_loop_count();
    if(std::isfinite(settings_.max_class_spread)) {
      spreads_.reset(new Side_class_spread<PolygonMesh>(layout_));
      stats_.class_spread_bound = (std::max)(settings_.max_class_spread, spreads_->largest());
    }
    remember();

    std::size_t resume_at = 0;
    cycle_budget_ = settings_.moves_per_cycle;
    for(;;) {
      std::vector<Id> openings = opening_order();
      bool success = false;
      const std::size_t hits_before = stats_.cycle_budget_hits;
      const std::size_t first = settings_.opening_scan == Opening_scan::resume ? resume_at % (std::max<std::size_t>)(openings.size(), 1) : 0;
      for(std::size_t i = 0; i < openings.size() && !stats_.budget_exhausted; ++i) {
        const std::size_t at = (first + i) % openings.size();
        if(known_to_fail(openings[at])) {
          ++stats_.openings_not_retried;
          continue;
        }
        if(try_cycle(openings[at])) {
          success = true;
          resume_at = at;
          break;
        }
        ++stats_.failed_openings;
        if(settings_.progress) {
          Cycle_report r = report();
          r.openings_tried = i + 1;
          r.openings = openings.size();
          settings_.progress(r);
        }
      }
      // The budget adapts to the mesh: while the first scan finds no cycle only because searches
      // ran out of moves (a fully crossed mesh, where a cycle may need 300 moves), the run starts
      // again with twice the budget. The openings cut by the budget are tried again, the others
      // would fail the same way, and the configurations their searches met are forgotten, else
      // each retry would stop at its first move. Meshes whose first scan closes a cycle are
      // simplified exactly as with the budget given.
      if(!success && !stats_.budget_exhausted && stats_.cycles == 0 && stats_.cycle_budget_hits > hits_before &&
         stats_.budget_doublings < max_budget_doublings) {
        ++stats_.budget_doublings;
        cycle_budget_ *= 2;
        for(Id s = 0; s < failed_.size(); ++s)
          if(failed_[s].valid && failed_[s].cut_by_budget) forget_failure(failed_[s]);
        seen_.clear();
        remember();
        continue;
      }
      if(!success || stats_.budget_exhausted) break;
      ++stats_.cycles;
      if(settings_.progress) settings_.progress(report());
      if(settings_.cycle_visitor) settings_.cycle_visitor(alive_chains(), report());
      if(settings_.memory == Configuration_memory::per_cycle) {
        seen_.clear();
        remember();
      }
    }
    // Summed afresh: the running total has seen many additions and subtractions.
    stats_.energy_after = layout_.total_measure().energy(layout_.energy_model().k());
    stats_.drift_after = layout_.total_measure().drift;
    stats_.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats_;
  }

  /// The separatrices of the current graph: the live ones, then the boundary split at its nodes.
  std::vector<Chain> alive_chains() const
  {
    std::vector<Chain> chains;
    for(Id s = 0; s < layout_.number_of_separatrices(); ++s)
      if(layout_.separatrix(s).alive) chains.push_back(layout_.separatrix(s).halfedges);
    if(layout_.has_border())
      append_boundary_separatrices(layout_.mesh(), layout_.indices(),
                                   [&](typename Layout::vertex_descriptor v) { return layout_.is_singular(v); }, chains);
    return chains;
  }

private:
  // P - X - B/2 stays as it is (Euler), with X the crossings and B the free ends.
  std::size_t patches() const
  {
    return std::size_t((2 * long(layout_.crossing_count()) + long(layout_.free_end_count()) + settings_.patch_offset) / 2);
  }

  Cycle_report report() const
  {
    return Cycle_report{stats_.cycles, layout_.total_energy(), layout_.alive_count(), layout_.crossing_count(), patches(),
                        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()};
  }

  // One applied move, enough to undo it.
  struct Applied
  {
    Id deleted = none; // killed by the move (opening, continuation)
    Id created = none; // added by the move (continuation, closing)
    halfedge_descriptor open[2]; // the ports left open; open[1], or both, null when fewer
  };

  struct Failure
  {
    bool valid = false;
    bool cut_by_budget = false; // a search ran out of moves: a larger budget might close a cycle
    std::vector<std::uint32_t> footprint; // vertices its searches looked at
  };

  // Opening moves, the most energetic separatrix first: the largest decrease (Sec. 3.4).
  std::vector<Id> opening_order() const
  {
    std::vector<Id> ids;
    for(Id s = 0; s < layout_.number_of_separatrices(); ++s)
      if(layout_.separatrix(s).alive && !layout_.separatrix(s).frozen) ids.push_back(s);
    std::stable_sort(ids.begin(), ids.end(), [&](Id a, Id b) {
      return layout_.separatrix(a).energy > layout_.separatrix(b).energy;
    });
    return ids;
  }

  bool out_of_budget()
  {
    if(stats_.budget_exhausted) return true;
    if(stats_.moves >= settings_.max_moves)
      stats_.exhausted_budget = Budget::max_moves;
    else if(std::isfinite(settings_.time_limit) &&
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count() >= settings_.time_limit)
      stats_.exhausted_budget = Budget::time_limit;
    stats_.budget_exhausted = stats_.exhausted_budget != Budget::none;
    return stats_.budget_exhausted;
  }

  // A configuration is rejected when seen before with lower or equal energy (Sec. 3.6).
  bool seen_no_worse(double energy) const
  {
    const auto it = seen_.find(layout_.configuration_hash());
    return it != seen_.end() && it->second <= energy + energy_tolerance;
  }
  void remember()
  {
    double& e = seen_.emplace(layout_.configuration_hash(), std::numeric_limits<double>::infinity()).first->second;
    e = (std::min)(e, layout_.total_energy());
  }

  // An opening that failed fails again while nothing its searches looked at has changed: the
  // searches see the same separatrices, so the same moves (up to the configurations seen in
  // between, which only ever reject more). Not retrying it is what makes the restart scan fast.
  bool known_to_fail(Id opening) const
  {
    return !settings_.retry_unchanged_openings && opening < failed_.size() && failed_[opening].valid;
  }

  // After a successful cycle: the openings whose searches looked at a vertex of a separatrix
  // that the cycle deleted or created are worth trying again.
  void forget_failures_around(const std::vector<Applied>& stack)
  {
    changed_.assign(layout_.indices().vertex_bound(), 0);
    for(const Applied& a : stack)
      for(Id s : {a.deleted, a.created})
        if(s != none)
          for(halfedge_descriptor h : layout_.separatrix(s).halfedges) {
            changed_[layout_.indices()(source(h, layout_.mesh()))] = 1;
            changed_[layout_.indices()(target(h, layout_.mesh()))] = 1;
          }
    for(Failure& f : failed_)
      if(f.valid && std::any_of(f.footprint.begin(), f.footprint.end(), [&](std::uint32_t v) { return changed_[v] != 0; }))
        forget_failure(f);
  }

  void forget_failure(Failure& f)
  {
    f.valid = false;
    kept_footprints_ -= f.footprint.size();
    f.footprint.clear();
    f.footprint.shrink_to_fit();
  }

  bool try_cycle(Id opening)
  {
    for(Port_enumeration& p : ports_) {
      p.footprint.clear();
      p.search.record_footprint(settings_.retry_unchanged_openings ? nullptr : &p.footprint);
    }
    std::vector<Applied> stack;
    const std::size_t hits_before = stats_.cycle_budget_hits;
    const bool closed = try_cycle(opening, stack);
    std::vector<std::uint32_t> footprint;
    for(Port_enumeration& p : ports_) {
      p.search.record_footprint(nullptr);
      footprint.insert(footprint.end(), p.footprint.begin(), p.footprint.end());
    }
    if(closed) {
      forget_failures_around(stack);
    } else if(!footprint.empty() && !stats_.budget_exhausted && // empty: rejected as seen at once
              kept_footprints_ + footprint.size() <= max_kept_footprints) {
      if(failed_.size() <= opening) failed_.resize(opening + 1);
      kept_footprints_ += footprint.size() - failed_[opening].footprint.size();
      failed_[opening] = Failure{true, stats_.cycle_budget_hits > hits_before, std::move(footprint)};
    }
    return closed;
  }

  bool try_cycle(Id opening, std::vector<Applied>& stack)
  {
    if(out_of_budget()) return false;
    cycle_start_energy_ = layout_.total_energy();
    cycle_moves_ = 0;
    const std::size_t count_before = layout_.number_of_separatrices();
    Applied a;
    a.deleted = opening;
    set_open(a, layout_.first_port(opening), layout_.last_port(opening));
    layout_.kill(opening);
    if(seen_no_worse(layout_.total_energy())) {
      ++stats_.rejected_as_seen;
      layout_.revive(opening);
      return false;
    }
    ++stats_.moves;
    ++cycle_moves_;
    remember();
    stack.push_back(a);
    if(depth_first(stack)) return true; // separatrices created and undone inside it stay, dead

    undo(stack.back());
    layout_.truncate(count_before);
    return false;
  }

  // Sec. 3.4-3.6: list the valid moves from the two open ports; a valid closing move is
  // taken at once; else the continuations, best resulting cycle energy first, depth first,
  // undoing each that leads nowhere. On a mesh with boundary there may be one open port (the
  // deleted separatrix ended free on the boundary), and a move may end a separatrix on the
  // boundary: with two ports open that closes one of them, and the search goes on from the other.
  bool depth_first(std::vector<Applied>& stack)
  {
    if(out_of_budget()) return false;
    if(cycle_moves_ >= cycle_budget_) {
      ++stats_.cycle_budget_hits;
      return false;
    }
    const halfedge_descriptor open0 = stack.back().open[0], open1 = stack.back().open[1]; // open1 may be null
    const double budget = cycle_start_energy_ - layout_.total_energy(); // minus the cycle's change
    // Resulting total energy of each move.
    auto result_energy = [&](const Candidate& c) {
      return layout_.total_energy() + c.energy - (c.deleted == none ? 0.0 : layout_.separatrix(c.deleted).energy);
    };
    // First the best few moves only (a search rarely needs more: most end in a budget hit
    // deeper down); all of them when the list runs past what those searches guarantee.
    std::vector<std::array<std::size_t, 3>> tried;
    for(int pass = 0; pass < 2; ++pass) {
      const std::size_t wanted = pass == 0 ? first_moves : 0;
      if(open1 == halfedge_descriptor()) {
        ports_[0].enumerate(open0, open1, budget, settings_.enumeration, wanted);
      } else if(worker_ != nullptr) {
        worker_->start([&] { ports_[1].enumerate(open1, open0, budget, settings_.enumeration, wanted); });
        try {
          ports_[0].enumerate(open0, open1, budget, settings_.enumeration, wanted);
        } catch(...) {
          worker_->wait(); // its job refers to this frame
          throw;
        }
        worker_->wait();
      } else {
        ports_[0].enumerate(open0, open1, budget, settings_.enumeration, wanted);
        ports_[1].enumerate(open1, open0, budget, settings_.enumeration, wanted);
      }
      std::vector<Candidate> candidates;
      double below = std::numeric_limits<double>::infinity(); // every continuation changing less was found
      const std::size_t searched = open1 == halfedge_descriptor() ? 1 : 2;
      for(std::size_t k = 0; k < searched; ++k) {
        Port_enumeration& p = ports_[k];
        candidates.insert(candidates.end(), std::make_move_iterator(p.found.begin()), std::make_move_iterator(p.found.end()));
        stats_.open_corridors += p.open_corridor ? 1 : 0;
        below = (std::min)(below, p.search.found_below());
      }
      stats_.path_searches += searched;

      std::vector<std::size_t> order(candidates.size());
      std::vector<char> closes(candidates.size());
      for(std::size_t i = 0; i < order.size(); ++i) {
        order[i] = i;
        closes[i] = closes_cycle(candidates[i], open0, open1) ? 1 : 0;
      }
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        if(closes[a] != closes[b]) return closes[a] > closes[b]; // closing moves first
        return result_energy(candidates[a]) < result_energy(candidates[b]);
      });

      bool more = false;
      for(std::size_t i : order) {
        const Candidate& c = candidates[i];
        const std::array<std::size_t, 3> key{layout_.indices()(c.from), layout_.indices()(c.to), std::size_t(c.deleted)};
        if(std::find(tried.begin(), tried.end(), key) != tried.end()) continue;
        if(c.deleted != none && !(c.energy - layout_.separatrix(c.deleted).energy < below)) {
          more = true; // moves the searches may have missed could come first from here on
          break;
        }
        tried.push_back(key);
        if(!(result_energy(c) < cycle_start_energy_ - energy_tolerance)) continue;
        if(c.deleted != none && !layout_.separatrix(c.deleted).alive) continue;
        Applied a = apply(c, open0, open1);
        if(a.open[0] == halfedge_descriptor() && layout_.bare_loop_count() > bare_loops_at_start_) {
          undo(a); // the cycle would leave a boundary loop without any node: its patch no disk
          continue;
        }
        if(a.open[0] == halfedge_descriptor() && spreads_ != nullptr && spreads_->largest() > stats_.class_spread_bound) {
          ++stats_.spread_rejections; // the shape guard (DESIGN.md section 4b): it may only prevent a cycle
          undo(a);
          continue;
        }
        if(seen_no_worse(layout_.total_energy())) {
          ++stats_.rejected_as_seen;
          undo(a);
          continue;
        }
        ++stats_.moves;
        ++cycle_moves_;
        remember();
        stack.push_back(a);
        if(a.open[0] == halfedge_descriptor()) return true; // no port left open: the cycle is closed
        if(depth_first(stack)) return true;
        undo(stack.back());
        stack.pop_back();
        ++stats_.rollbacks;
        if(stats_.budget_exhausted || cycle_moves_ >= cycle_budget_) return false;
      }
      if(!more) return false;
    }
    return false;
  }

  // The ports open after move `c`: the other open port unless `c` closes it, and the far end of
  // the separatrix a continuation deletes unless that end is free on the boundary.
  std::array<halfedge_descriptor, 2> open_after(const Candidate& c, halfedge_descriptor open0, halfedge_descriptor open1) const
  {
    const halfedge_descriptor other = c.from == open0 ? open1 : open0;
    if(c.deleted == none) return {c.to == other ? halfedge_descriptor() : other, halfedge_descriptor()};
    const halfedge_descriptor freed =
        layout_.first_port(c.deleted) == c.to ? layout_.last_port(c.deleted) : layout_.first_port(c.deleted);
    return {other, freed};
  }

  bool closes_cycle(const Candidate& c, halfedge_descriptor open0, halfedge_descriptor open1) const
  {
    const std::array<halfedge_descriptor, 2> left = open_after(c, open0, open1);
    return left[0] == halfedge_descriptor() && (left[1] == halfedge_descriptor() || layout_.is_free_end(left[1]));
  }

  // The open ports of `a`, null for none: the first one set if any. A free end is not open.
  void set_open(Applied& a, halfedge_descriptor p, halfedge_descriptor q) const
  {
    if(p != halfedge_descriptor() && layout_.is_free_end(p)) p = halfedge_descriptor();
    if(q != halfedge_descriptor() && layout_.is_free_end(q)) q = halfedge_descriptor();
    if(p == halfedge_descriptor()) std::swap(p, q);
    a.open[0] = p;
    a.open[1] = q;
  }

  Applied apply(const Candidate& c, halfedge_descriptor open0, halfedge_descriptor open1)
  {
    Applied a;
    const std::array<halfedge_descriptor, 2> left = open_after(c, open0, open1);
    set_open(a, left[0], left[1]);
    if(c.deleted != none) {
      a.deleted = c.deleted;
      layout_.kill(c.deleted);
    }
    a.created = layout_.add(c.path);
    return a;
  }

  void undo(const Applied& a)
  {
    if(a.created != none) layout_.kill(a.created);
    if(a.deleted != none) layout_.revive(a.deleted);
  }

  // The moves from one open port (Sec. 3.5): its corridor tells which separatrices a
  // continuation may delete; the path search finds the least-energy separatrix to each target.
  // One per open port, so that both run at once.
  struct Port_enumeration
  {
    Port_enumeration(const Layout& layout, Staircase_distances<PolygonMesh>& stairs) : search(layout, &stairs), corridor(layout) {}

    void enumerate(halfedge_descriptor from, halfedge_descriptor other, double budget, Candidate_enumeration how,
                   std::size_t wanted)
    {
      found.clear();
      const bool walled = how == Candidate_enumeration::corridors && corridor.walk(from, other);
      open_corridor = how == Candidate_enumeration::corridors && !walled;
      search.search(from, other, budget, found, walled ? &corridor : nullptr, wanted);
    }

    Path_search<PolygonMesh> search;
    Corridor<PolygonMesh> corridor;
    std::vector<Candidate> found;
    std::vector<std::uint32_t> footprint;
    bool open_corridor = false;
  };

  Layout& layout_;
  std::vector<Failure> failed_; // per opening separatrix
  // Footprints kept, in vertices: past the cap (256 MB) a failed opening is simply retried.
  std::size_t kept_footprints_ = 0;
  static constexpr std::size_t max_kept_footprints = std::size_t(1) << 26;
  std::vector<char> changed_;
  Staircase_distances<PolygonMesh> stairs_; // shared by the two searches
  Port_enumeration ports_[2];
  std::unique_ptr<Worker_thread> worker_;
  std::unique_ptr<Side_class_spread<PolygonMesh>> spreads_; // with a finite max_class_spread only
  Settings settings_;
  Simplification_statistics stats_;
  std::unordered_map<std::uint64_t, double> seen_;
  std::chrono::steady_clock::time_point start_;
  double cycle_start_energy_ = 0;
  std::size_t bare_loops_at_start_ = 0;
  std::size_t cycle_moves_ = 0;
  std::size_t cycle_budget_ = 0; // moves_per_cycle, doubled while the first scan finds nothing for want of moves
};

} // namespace internal
} // namespace Quad_domains
} // namespace CGAL

#endif
