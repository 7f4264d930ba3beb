#include "assembly/Assemble.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/Error.hpp"

namespace oversea {
namespace {

using Clock = std::chrono::steady_clock;

Real seconds_since(Clock::time_point start) {
  return std::chrono::duration<Real>(Clock::now() - start).count();
}

/// Axis-aligned box in the inertial frame.
struct Box {
  Vec3 min = Vec3::Constant(std::numeric_limits<Real>::max());
  Vec3 max = Vec3::Constant(-std::numeric_limits<Real>::max());
  bool contains(const Vec3& p) const {
    return (p.array() >= min.array()).all() && (p.array() <= max.array()).all();
  }
  bool overlaps(const Box& o) const {
    return (min.array() <= o.max.array()).all() && (o.min.array() <= max.array()).all();
  }
};

// Inertial box around a reference-frame box moved by `t` (its eight corners).
Box inertial_box(const Vec3& lo, const Vec3& hi, const RigidTransform& t) {
  Box b;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(),
                      (k & 4) ? hi.z() : lo.z());
    const Vec3 x = t.apply_to_point(corner);
    b.min = b.min.cwiseMin(x);
    b.max = b.max.cwiseMax(x);
  }
  // Pad by a relative round-off so points on the box survive the rotation.
  const Vec3 pad = 1e-9 * (b.max - b.min) + Vec3::Constant(1e-12);
  b.min -= pad;
  b.max += pad;
  return b;
}

constexpr int unreached = std::numeric_limits<int>::max();

// Face-layer distance from the `seed` cells, walking only through `passable`
// cells, up to `max_layers` (seeds are 0, unreached cells `unreached`).
std::vector<int> layers_from(const CellLocator& locator, const std::vector<char>& seed,
                             const std::vector<char>& passable, int max_layers) {
  const Index n = static_cast<Index>(seed.size());
  std::vector<int> layer(n, unreached);
  std::vector<Index> front, next;
  for (Index c = 0; c < n; ++c) {
    if (seed[c]) {
      layer[c] = 0;
      front.push_back(c);
    }
  }
  for (int depth = 1; depth <= max_layers && !front.empty(); ++depth) {
    next.clear();
    for (Index c : front) {
      for (Index nb : locator.neighbours(c)) {
        if (layer[nb] == unreached && passable[nb]) {
          layer[nb] = depth;
          next.push_back(nb);
        }
      }
    }
    front.swap(next);
  }
  return layer;
}

/// Working state of one grid during assembly.
struct GridWork {
  const OversetGrid* grid = nullptr;
  const CellLocator* locator = nullptr;
  RigidTransform inverse;
  int priority = 0;
  Box box;
  std::vector<Vec3> centre;  // inertial
  std::vector<char> body_hole, covered, forced, near_hole;
  // Cut by a body that no grid fits with walls, and within fringe_layers of
  // such a cell: that body's surface is in no grid.
  std::vector<char> unfitted_hole, near_unfitted_hole;
  std::vector<CellRef> best;  // best-resolving other grid's containing cell
  std::vector<CellStatus> status;
  Real seconds = 0;

  Index n_cells() const { return static_cast<Index>(centre.size()); }
  Real volume(Index c) const { return grid->geometry->cell_volume[c]; }
};

class Assembler {
 public:
  Assembler(const std::vector<OversetGrid>& grids, const AssemblyOptions& options,
            const OversetConnectivity* hints)
      : m_options(options) {
    m_work.resize(grids.size());
    m_owned_locators.resize(grids.size());
    for (std::size_t g = 0; g < grids.size(); ++g)
      prepare(static_cast<int>(g), grids[g]);
    if (hints && hints->search_hints.size() == grids.size()) {
      bool match = true;
      for (std::size_t g = 0; g < grids.size(); ++g)
        match = match && hints->search_hints[g].size() == m_work[g].centre.size();
      if (match)
        m_hints = hints;
    }
  }

  OversetConnectivity run() {
    const Clock::time_point start = Clock::now();
    cut_body_holes();
    find_candidates();
    mark_forced_receptors();
    resolve_coverage();
    OversetConnectivity out = interpolate();
    out.seconds = seconds_since(start);
    check_orphan_limit(out, m_options.max_orphans);
    return out;
  }

 private:
  const AssemblyOptions& m_options;
  std::vector<GridWork> m_work;
  std::vector<std::unique_ptr<CellLocator>> m_owned_locators;
  const OversetConnectivity* m_hints = nullptr;

  int n_grids() const { return static_cast<int>(m_work.size()); }

  void prepare(int g, const OversetGrid& grid) {
    const std::string where = "overset assembly, grid '" + grid.name + "': ";
    require_input(grid.topology && grid.geometry, where + "has no mesh or geometry");
    const MeshTopology& t = *grid.topology;
    require_input(t.n_owned_cells == t.n_cells(),
                  where + "is one rank's part of a grid; assembly needs whole grids for now");
    require_input(grid.geometry->cell_centre.size() == static_cast<std::size_t>(t.n_cells()),
                  where + "geometry does not match the topology");
    GridWork& w = m_work[g];
    w.grid = &grid;
    if (grid.locator) {
      w.locator = grid.locator.get();
    } else {
      m_owned_locators[g] = std::make_unique<CellLocator>(t, *grid.geometry);
      w.locator = m_owned_locators[g].get();
    }
    w.inverse = grid.transform.inverse();
    w.priority = grid.priority.value_or(0);
    w.box = inertial_box(w.locator->box_min(), w.locator->box_max(), grid.transform);
    const Index n = t.n_cells();
    w.centre.resize(n);
    const Mat3 r = grid.transform.rotation.toRotationMatrix();
    for (Index c = 0; c < n; ++c)
      w.centre[c] = r * grid.geometry->cell_centre[c] + grid.transform.translation;
    w.body_hole.assign(n, 0);
    w.covered.assign(n, 0);
    w.forced.assign(n, 0);
    w.near_hole.assign(n, 0);
    w.unfitted_hole.assign(n, 0);
    w.near_unfitted_hole.assign(n, 0);
    w.best.assign(n, CellRef{});
    w.status.assign(n, CellStatus::field);
    for (const std::string& p : grid.overset_patches) {
      require_input(t.find_patch(p) >= 0, where + "overset patch '" + p + "' does not exist");
    }
    for (const std::string& p : grid.wall_patches) {
      require_input(t.find_patch(p) >= 0, where + "wall patch '" + p + "' does not exist");
    }
  }

  // A cell whose centre lies inside any body (its own grid's included) is a
  // hole. Points go into the body's frame; the body's tree never moves.
  void cut_body_holes() {
    for (int b = 0; b < n_grids(); ++b) {
      const BodySolid* body = m_work[b].grid->body.get();
      if (!body)
        continue;
      const bool fitted = !m_work[b].grid->wall_patches.empty();
      const Box body_box =
          inertial_box(body->box_min(), body->box_max(), m_work[b].grid->transform);
      for (GridWork& w : m_work) {
        if (!w.box.overlaps(body_box))
          continue;
        const Clock::time_point start = Clock::now();
        for (Index c = 0; c < w.n_cells(); ++c) {
          if (body_box.contains(w.centre[c]) &&
              (!w.body_hole[c] || (!fitted && !w.unfitted_hole[c])) &&
              body->contains(m_work[b].inverse.apply_to_point(w.centre[c]))) {
            w.body_hole[c] = 1;
            w.unfitted_hole[c] = w.unfitted_hole[c] || !fitted;
          }
        }
        w.seconds += seconds_since(start);
      }
    }
  }

  // True when cell (h, d) resolves a point better than cell (g, c).
  bool better(int h, Index d, int g, Index c) const {
    if (m_work[h].priority != m_work[g].priority)
      return m_work[h].priority > m_work[g].priority;
    return m_options.implicit_hole_cutting &&
           m_work[h].volume(d) < m_options.volume_ratio_margin * m_work[g].volume(c);
  }

  // Ranking among candidate donors of one point: priority, then size; on a
  // tie the grid listed first.
  bool ranks_above(int h1, Index d1, int h2, Index d2) const {
    if (m_work[h1].priority != m_work[h2].priority)
      return m_work[h1].priority > m_work[h2].priority;
    return m_work[h1].volume(d1) < m_work[h2].volume(d2);
  }

  Index hint_for(int g, Index c, int h, const std::vector<Index>& last_found) const {
    if (m_hints) {
      const CellRef& previous = m_hints->search_hints[g][c];
      if (previous.grid == h)
        return static_cast<Index>(previous.cell);
    }
    return last_found[h];
  }

  // For every cell not in a body, the best other grid's non-hole cell that
  // contains its centre. The previous connectivity's answer, else the donor of
  // the cell searched just before (cells are numbered with locality), is
  // tried first with its neighbours.
  void find_candidates() {
    for (int g = 0; g < n_grids(); ++g) {
      GridWork& w = m_work[g];
      std::vector<int> others;
      for (int h = 0; h < n_grids(); ++h) {
        if (h != g && w.box.overlaps(m_work[h].box))
          others.push_back(h);
      }
      if (others.empty())
        continue;
      const Clock::time_point start = Clock::now();
      std::vector<Index> last_found(n_grids(), -1);
      for (Index c = 0; c < w.n_cells(); ++c) {
        if (w.body_hole[c])
          continue;
        CellRef best;
        for (int h : others) {
          const GridWork& o = m_work[h];
          if (!o.box.contains(w.centre[c]))
            continue;
          const Index d = o.locator->locate(o.inverse.apply_to_point(w.centre[c]),
                                            hint_for(g, c, h, last_found));
          if (d < 0)
            continue;
          last_found[h] = d;
          if (o.body_hole[d])
            continue;
          if (!best.valid() || ranks_above(h, d, best.grid, static_cast<Index>(best.cell)))
            best = CellRef{h, d};
        }
        w.best[c] = best;
        w.covered[c] = best.valid() && better(best.grid, static_cast<Index>(best.cell), g, c);
      }
      w.seconds += seconds_since(start);
    }
  }

  // Cells next to overset patches, and cells within fringe_layers of a body
  // hole, must be interpolated: they have no neighbour value otherwise.
  void mark_forced_receptors() {
    for (GridWork& w : m_work) {
      const MeshTopology& t = *w.grid->topology;
      for (const std::string& name : w.grid->overset_patches) {
        const Patch& p = t.patches[t.find_patch(name)];
        for (Index f = p.first_face; f < p.first_face + p.n_faces; ++f) {
          if (!w.body_hole[t.owner[f]])
            w.forced[t.owner[f]] = 1;
        }
      }
      std::vector<char> passable(w.n_cells());
      for (Index c = 0; c < w.n_cells(); ++c)
        passable[c] = !w.body_hole[c];
      const std::vector<int> layer =
          layers_from(*w.locator, w.body_hole, passable, m_options.fringe_layers);
      for (Index c = 0; c < w.n_cells(); ++c) {
        w.near_hole[c] = layer[c] > 0 && layer[c] != unreached;
        if (w.near_hole[c] && !w.covered[c])
          w.forced[c] = 1;
      }
      const std::vector<int> unfitted =
          layers_from(*w.locator, w.unfitted_hole, passable, m_options.fringe_layers);
      for (Index c = 0; c < w.n_cells(); ++c)
        w.near_unfitted_hole[c] = unfitted[c] > 0 && unfitted[c] != unreached;
    }
  }

  // Keeps the overlap: a receptor whose donor is not a field cell makes that
  // donor field when it was only covered (it is the finer of the two), or
  // becomes field itself when the donor must be a receptor anyway (next to an
  // overset boundary or a body hole). Covered flags only ever clear, so this
  // converges; usually in two or three sweeps.
  void resolve_coverage() {
    for (;;) {
      set_statuses();
      bool changed = false;
      for (int g = 0; g < n_grids(); ++g) {
        GridWork& w = m_work[g];
        for (Index c = 0; c < w.n_cells(); ++c) {
          if (w.status[c] != CellStatus::receptor || !w.best[c].valid())
            continue;
          GridWork& o = m_work[w.best[c].grid];
          const Index d = static_cast<Index>(w.best[c].cell);
          if (o.status[d] == CellStatus::field)
            continue;
          if (o.covered[d] && !o.forced[d] && !o.near_hole[d]) {
            o.covered[d] = 0;
            changed = true;
          } else if (w.covered[c] && !w.forced[c] && !w.near_hole[c]) {
            w.covered[c] = 0;
            changed = true;
          }
        }
      }
      if (!changed)
        return;
    }
  }

  void set_statuses() {
    for (GridWork& w : m_work) {
      const Index n = w.n_cells();
      std::vector<char> field(n), passable(n);
      for (Index c = 0; c < n; ++c) {
        field[c] = !w.body_hole[c] && !w.covered[c] && !w.forced[c];
        passable[c] = !w.body_hole[c];
      }
      // Fringe layers count from field cells only. Forced receptors (next to
      // an overset boundary or a body hole) are receptors whatever their
      // layer, but do not seed layers of their own: a covered cell beyond
      // fringe_layers of the field is a hole even beside a forced receptor.
      const std::vector<int> layer =
          layers_from(*w.locator, field, passable, m_options.fringe_layers);
      for (Index c = 0; c < n; ++c) {
        if (w.body_hole[c])
          w.status[c] = CellStatus::hole;
        else if (field[c])
          w.status[c] = CellStatus::field;
        else if (w.forced[c] || layer[c] != unreached)
          w.status[c] = CellStatus::receptor;
        else
          w.status[c] = CellStatus::hole;
      }
    }
  }

  // The walk's buffers, kept across receptors: thousands are indirect, and
  // moving grids assemble at every corrector.
  struct WalkScratch {
    std::vector<Index> front, next;
    std::unordered_set<Index> seen;
  };

  // Containing cell of receptor (g, c) that its stencil is built on: its best
  // candidate if that is a field cell, else the best field cell of any other
  // grid (`direct`). Failing both, the cells (receptors or holes) of other
  // grids containing its centre, best-ranked first, go to `others`: the
  // field cells around one of them will make the stencil.
  CellRef choose_donor(int g, Index c, std::vector<CellRef>& others, bool& near) const {
    others.clear();
    near = false;
    const GridWork& w = m_work[g];
    const CellRef first = w.best[c];
    if (first.valid() && m_work[first.grid].status[first.cell] == CellStatus::field)
      return first;
    CellRef best_field;
    // Each other grid's cell that `locate` finds for the centre: the best
    // field cell, or a candidate in `others`.
    auto search = [&](auto&& locate) {
      for (int h = 0; h < n_grids(); ++h) {
        const GridWork& o = m_work[h];
        if (h == g || !o.box.contains(w.centre[c]))
          continue;
        const Index d = locate(h, o.inverse.apply_to_point(w.centre[c]));
        if (d < 0)
          continue;
        if (o.status[d] != CellStatus::field) {
          others.push_back(CellRef{h, d});
        } else if (!best_field.valid() ||
                   ranks_above(h, d, best_field.grid, static_cast<Index>(best_field.cell))) {
          best_field = CellRef{h, d};
        }
      }
    };
    search([&](int h, const Vec3& at) {
      const Index hint = first.grid == h ? static_cast<Index>(first.cell) : -1;
      return m_work[h].locator->locate(at, hint);
    });
    if (!best_field.valid() && others.empty()) {
      // No grid contains the centre. A cell centre can lie in the sliver
      // between a grid's wall faces (warped quadrilaterals, split about
      // their centres) and its body's triangulation (split along a
      // diagonal): outside the body, so not a hole, and outside the grid.
      // A cell it lies just outside of is then its containing cell.
      near = true;
      search(
          [&](int h, const Vec3& at) { return m_work[h].locator->locate_near(at, k_near_slack); });
    }
    if (!best_field.valid()) {  // only then are `others` used
      std::sort(others.begin(), others.end(), [&](const CellRef& a, const CellRef& b) {
        return ranks_above(a.grid, static_cast<Index>(a.cell), b.grid, static_cast<Index>(b.cell));
      });
    }
    return best_field;
  }

  // The first of `others` (receptor or hole cells containing receptor
  // (g, c)'s centre) with field cells around it, which go to `cells`; invalid
  // if none has. Not beside a hole cut by a body that no grid fits with
  // walls: there interpolating from the field around would hide that the
  // body's surface is in no grid (an orphan says so).
  CellRef indirect_donor(int g, Index c, const std::vector<CellRef>& others,
                         std::vector<Index>& cells, WalkScratch& scratch) const {
    if (m_work[g].near_unfitted_hole[c])
      return CellRef{};
    for (const CellRef& d : others) {
      field_cells_around(d.grid, static_cast<Index>(d.cell), cells, scratch);
      if (!cells.empty())
        return d;
    }
    return CellRef{};
  }

  // Field cells around the non-field cell (h, d): those of the first face
  // layer that has any (at most indirect_layers() out), and those one more
  // step of the walk finds beyond it (from that layer's receptors and cut
  // cells), so that the linear fit has points on more than one side. The walk
  // crosses receptors (a fringe) and cells cut by a body (straddling a wall),
  // never cells cut because a finer grid covers them: beyond those the field
  // is far from the receptor, and the honest answer is an orphan. This is the
  // stencil of a receptor whose containing cell is not a field cell. Using
  // these instead of the receptor or hole itself keeps every receptor row's
  // donors field cells, so receptor rows never chain into one another: chains
  // can close into cycles whose blocks are singular (with hull, sail and
  // background, the momentum ILU failed on them). Empty when no field cell
  // is that close.
  void field_cells_around(int h, Index d, std::vector<Index>& cells, WalkScratch& scratch) const {
    const GridWork& o = m_work[h];
    cells.clear();
    std::vector<Index>&front = scratch.front, &next = scratch.next;
    std::unordered_set<Index>& seen = scratch.seen;
    front.assign(1, d);
    seen.clear();
    seen.insert(d);
    int last = indirect_layers();
    for (int layer = 1; layer <= last && !front.empty(); ++layer) {
      next.clear();
      for (Index c : front) {
        for (Index nb : o.locator->neighbours(c)) {
          if (!seen.insert(nb).second)
            continue;
          if (o.status[nb] == CellStatus::field)
            cells.push_back(nb);
          else if (o.status[nb] == CellStatus::receptor || o.body_hole[nb])
            next.push_back(nb);
        }
      }
      if (!cells.empty() && last > layer + 1)
        last = layer + 1;
      front.swap(next);
    }
  }

  // The field begins fringe_layers + 1 layers from a hole, so a hole cell
  // straddling a wall near a junction may first meet it one layer deeper.
  // Farther field cells would not resolve the receptor's neighbourhood.
  int indirect_layers() const { return m_options.fringe_layers + 2; }

  // How far outside a cell (barycentric, of its size) a centre that no cell
  // contains may lie and still take it: the sliver of a warped wall face is
  // a small fraction of its cell's height.
  static constexpr Real k_near_slack = 0.05;

  OversetConnectivity interpolate() {
    OversetConnectivity out;
    out.status.resize(n_grids());
    out.receptor_index.resize(n_grids());
    out.search_hints.resize(n_grids());
    out.outranked.resize(n_grids());
    out.statistics.resize(n_grids());
    std::vector<Vec3> stencil;
    std::vector<Real> weights;
    std::vector<Index> around;
    std::vector<CellRef> others;
    WalkScratch scratch;
    for (int g = 0; g < n_grids(); ++g) {
      GridWork& w = m_work[g];
      const Clock::time_point start = Clock::now();
      GridStatistics& s = out.statistics[g];
      s.name = w.grid->name;
      s.n_cells = w.n_cells();
      out.receptor_index[g].assign(w.n_cells(), -1);
      for (Index c = 0; c < w.n_cells(); ++c) {
        if (w.status[c] != CellStatus::receptor)
          continue;
        bool near = false;
        CellRef donor = choose_donor(g, c, others, near);
        const bool direct = donor.valid();
        if (!direct)
          donor = indirect_donor(g, c, others, around, scratch);
        if (!donor.valid()) {
          w.status[c] = CellStatus::orphan;
          out.orphans.push_back({CellRef{g, c}, w.centre[c]});
          continue;
        }
        const GridWork& o = m_work[donor.grid];
        const Index d = static_cast<Index>(donor.cell);
        const MeshGeometry& geo = *o.grid->geometry;
        const Index first = static_cast<Index>(out.donors.size());
        stencil.clear();
        if (direct) {
          stencil.push_back(geo.cell_centre[d]);
          out.donors.push_back(donor);
          for (Index nb : o.locator->neighbours(d)) {
            if (o.status[nb] == CellStatus::field) {
              stencil.push_back(geo.cell_centre[nb]);
              out.donors.push_back(CellRef{donor.grid, nb});
            }
          }
        } else {
          for (Index nb : around) {
            stencil.push_back(geo.cell_centre[nb]);
            out.donors.push_back(CellRef{donor.grid, nb});
          }
        }
        const std::size_t linear_size = stencil.size();
        // Weights are invariant under rigid motion: compute them in the
        // donor grid's frame, where its centres already are.
        const Vec3 at = o.inverse.apply_to_point(w.centre[c]);
        InterpolationMethod method = InterpolationMethod::linear;
        bool quadratic = false;
        if (m_options.interpolation_degree >= 2 && direct) {
          // The second layer: field neighbours of the first, each once.
          for (std::size_t k = 1; k < linear_size; ++k) {
            for (Index nb : o.locator->neighbours(static_cast<Index>(out.donors[first + k].cell))) {
              if (nb == d || o.status[nb] != CellStatus::field)
                continue;
              bool seen = false;
              for (std::size_t q = first; q < out.donors.size() && !seen; ++q)
                seen = out.donors[q].cell == nb;
              if (!seen) {
                stencil.push_back(geo.cell_centre[nb]);
                out.donors.push_back(CellRef{donor.grid, nb});
              }
            }
          }
          weights.resize(stencil.size());
          quadratic = quadratic_interpolation_weights(at, stencil, m_options, weights);
          if (quadratic) {
            method = InterpolationMethod::quadratic;
          } else {
            stencil.resize(linear_size);
            out.donors.resize(first + linear_size);
          }
        }
        if (!quadratic) {
          weights.resize(stencil.size());
          method = interpolation_weights(at, stencil, m_options, weights);
        }
        out.weights.insert(out.weights.end(), weights.begin(), weights.end());
        out.donor_offsets.push_back(first + static_cast<Index>(stencil.size()));
        out.methods.push_back(method);
        out.receptor_index[g][c] = static_cast<Index>(out.receptors.size());
        if (!direct) {
          out.indirect_donor_cases.push_back(static_cast<Index>(out.receptors.size()));
          ++s.n_indirect_donor;
        }
        if (near)
          ++s.n_near_donor;
        if (method == InterpolationMethod::inverse_distance)
          ++s.n_inverse_distance;
        out.receptors.push_back(CellRef{g, c});
      }
      w.seconds += seconds_since(start);
    }
    for (int g = 0; g < n_grids(); ++g) {
      const GridWork& w = m_work[g];
      GridStatistics& s = out.statistics[g];
      for (Index c = 0; c < w.n_cells(); ++c) {
        switch (w.status[c]) {
          case CellStatus::field:
            ++s.n_field;
            break;
          case CellStatus::receptor:
            ++s.n_receptor;
            break;
          case CellStatus::hole:
            ++s.n_hole;
            break;
          case CellStatus::orphan:
            ++s.n_orphan;
            break;
        }
        s.n_body_hole += w.body_hole[c];
        const CellRef& b = w.best[c];
        if (w.status[c] != CellStatus::hole && b.valid() &&
            m_work[b.grid].status[b.cell] != CellStatus::hole)
          s.overlap_volume += w.volume(c);
      }
      s.seconds = w.seconds;
      out.status[g] = w.status;
      out.search_hints[g] = w.best;
    }
    // After all statuses: a field cell is outranked where the best other
    // grid's cell at its centre is field too and ranks above it (by any
    // margin, the first grid listed on a tie).
    for (int g = 0; g < n_grids(); ++g) {
      const GridWork& w = m_work[g];
      out.outranked[g].assign(static_cast<std::size_t>(w.n_cells()), 0);
      for (Index c = 0; c < w.n_cells(); ++c) {
        const CellRef& b = w.best[c];
        if (w.status[c] != CellStatus::field || !b.valid() ||
            m_work[b.grid].status[b.cell] != CellStatus::field)
          continue;
        const Index d = static_cast<Index>(b.cell);
        out.outranked[g][c] =
            ranks_above(b.grid, d, g, c) || (!ranks_above(g, c, b.grid, d) && b.grid < g);
      }
    }
    return out;
  }
};

}  // namespace

void check_orphan_limit(const OversetConnectivity& out, int max_orphans,
                        const std::string& where_written) {
  if (static_cast<Index>(out.orphans.size()) <= max_orphans)
    return;
  std::ostringstream m;
  m << "overset assembly: " << out.orphans.size() << " orphan cells (receptors without a donor)"
    << " exceed max_orphans (" << max_orphans << ")";
  for (int g = 0; g < static_cast<int>(out.statistics.size()); ++g) {
    const GridStatistics& s = out.statistics[g];
    if (s.n_orphan == 0)
      continue;
    m << "; grid '" << s.name << "': " << s.n_orphan << " orphans, first at";
    int shown = 0;
    for (const auto& o : out.orphans) {
      if (o.cell.grid != g || shown == 3)
        continue;
      m << (shown ? ", " : " ") << "cell " << o.cell.cell << " (" << o.location.x() << ", "
        << o.location.y() << ", " << o.location.z() << ")";
      ++shown;
    }
  }
  if (!where_written.empty())
    m << "; all of them are in " << where_written;
  m << ". Enlarge the background or move the grid so every overset boundary lies inside "
       "another grid, or give the grids more overlap where they meet";
  throw InputError(m.str());
}

std::vector<int> OversetConnectivity::iblank_of(int grid) const {
  std::vector<int> out(status[grid].size());
  std::transform(status[grid].begin(), status[grid].end(), out.begin(),
                 [](CellStatus s) { return iblank(s); });
  return out;
}

OversetConnectivity assemble(const std::vector<OversetGrid>& grids, const AssemblyOptions& options,
                             const OversetConnectivity* hints) {
  require_input(options.fringe_layers >= 1, "overset assembly: fringe_layers must be at least 1");
  return Assembler(grids, options, hints).run();
}

}  // namespace oversea
