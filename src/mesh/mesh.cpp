#include "grainshock/mesh/mesh.hpp"

#include "grainshock/parallel/communicator.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <utility>

namespace grainshock {

namespace {

bool periodic_along(const BoundarySet& bc, int d) {
  return bc.kind[d][0] == BoundaryKind::Periodic && bc.kind[d][1] == BoundaryKind::Periodic;
}

}  // namespace

BlockBox block_box(const BlockGrid& g, const LogicalLocation& loc) {
  BlockBox box;
  box.level = loc.level;
  const double scale = 1.0 / static_cast<double>(1LL << loc.level);
  for (int d = 0; d < 3; ++d) {
    box.lx[d] = loc.lx[d];
    if (d < g.dim) {
      box.dx[d] = g.dx[d] * scale;
      box.lower[d] = g.lower[d] + static_cast<double>(loc.lx[d]) * g.cells[d] * box.dx[d];
    } else {
      box.dx[d] = g.dx[d];
      box.lower[d] = g.lower[d];
    }
  }
  return box;
}

BlockTree Mesh::root_tree(const BlockGrid& root, const BoundarySet& bc, int max_level) {
  const std::array<int, 3> blocks = {root.blocks[0], root.blocks[1], root.blocks[2]};
  const std::array<bool, 3> periodic = {periodic_along(bc, 0), periodic_along(bc, 1), periodic_along(bc, 2)};
  return BlockTree(root.dim, blocks, periodic, max_level);
}

Mesh::Mesh(const BlockGrid& root, const BoundarySet& bc, BlockTree tree) : grid_(root), bc_(bc), tree_(std::move(tree)) {
  for (int d = 0; d < root.dim; ++d)
    if (tree_.root_blocks()[d] != root.blocks[d]) throw std::invalid_argument("Mesh: tree and grid root blocks differ");
  rebuild();
}

double Mesh::finest_dx(int d) const {
  const int finest = tree_.finest_level();
  return d < grid_.dim ? grid_.dx[d] / static_cast<double>(1LL << finest) : grid_.dx[d];
}

std::vector<BlockTree::Origin> Mesh::adapt(const std::vector<int>& flags) {
  auto origins = tree_.adapt(flags);
  rebuild();
  return origins;
}

int Mesh::owner(int global_slot) const {
  return static_cast<int>(std::upper_bound(first_.begin(), first_.end(), global_slot) - first_.begin()) - 1;
}

namespace {

// What block b of the tree reads of other blocks: every block across its
// faces, edges and corners, with whether that one is coarser (its ghosts
// are read too) and the offset it lies at, and the faces of finer blocks
// across its faces (fine global slot, direction, side of b they lie on).
struct NeededBlock {
  int leaf;
  bool coarser;
  std::array<int, 3> offset;
};
struct BlockNeeds {
  std::vector<NeededBlock> blocks;
  std::vector<std::array<int, 3>> fine_faces;
};

// The cells a block reads of a neighbour across `offset`: along each
// direction with a non-zero offset, the neighbour's 2 ng cells next to the
// shared boundary (restriction from a finer neighbour reaches deepest: ng
// coarse ghosts cover 2 ng fine cells; prolongation slopes reach ng/2 + 1
// coarse cells); along the others its whole interior. As [lo, hi) in
// local (with-ghost) indices.
struct CellRange {
  int lo[3], hi[3];
};
CellRange cells_read_across(const BlockGrid& g, const std::array<int, 3>& offset) {
  CellRange r;
  for (int d = 0; d < 3; ++d) {
    const int ng = g.ghosts(d), n = g.cells[d], depth = std::min(2 * g.ng, n);
    r.lo[d] = ng;
    r.hi[d] = ng + n;
    if (d >= g.dim || offset[d] == 0) continue;
    if (offset[d] > 0)
      r.hi[d] = ng + depth;  // the neighbour lies above: its lowest cells
    else
      r.lo[d] = ng + n - depth;
  }
  return r;
}

// What one rank sends another of one block: the box of its interior any
// block there reads (the union of cells_read_across), and whether the whole
// block, ghosts included, is wanted too (it is coarser than one there).
struct BlockTraffic {
  bool whole = false;
  CellRange box = {{1 << 30, 1 << 30, 1 << 30}, {0, 0, 0}};
  void add(const BlockGrid& g, const NeededBlock& n) {
    whole = whole || n.coarser;
    const CellRange r = cells_read_across(g, n.offset);
    for (int d = 0; d < 3; ++d) box.lo[d] = std::min(box.lo[d], r.lo[d]), box.hi[d] = std::max(box.hi[d], r.hi[d]);
  }
};

BlockNeeds needs_of(const BlockTree& tree, int b) {
  BlockNeeds n;
  const int dim = tree.dim();
  for (int oz = dim > 2 ? -1 : 0; oz <= (dim > 2 ? 1 : 0); ++oz)
    for (int oy = dim > 1 ? -1 : 0; oy <= (dim > 1 ? 1 : 0); ++oy)
      for (int ox = -1; ox <= 1; ++ox) {
        if (!ox && !oy && !oz) continue;
        const std::array<int, 3> off = {ox, oy, oz};
        const NeighborSet s = tree.neighbors(b, off);
        if (s.kind == NeighborSet::Kind::Boundary) continue;
        int dir = -1, nonzero = 0;
        for (int d = 0; d < dim; ++d)
          if (off[d]) dir = d, ++nonzero;
        for (int leaf : s.leaves) {
          n.blocks.push_back({leaf, s.kind == NeighborSet::Kind::Coarser, off});
          if (s.kind == NeighborSet::Kind::Finer && nonzero == 1) n.fine_faces.push_back({leaf, dir, off[dir] > 0});
        }
      }
  return n;
}

// The rounds of mesh/block_exchange.hpp from what this rank receives and
// sends (per peer, in global slot order).
BlockExchange build_exchange(const BlockGrid& grid, const std::map<int, std::map<int, BlockTraffic>>& recv_blocks,
                          const std::map<int, std::map<int, BlockTraffic>>& send_blocks,
                          const std::map<int, std::set<std::array<int, 3>>>& recv_faces,
                          const std::map<int, std::set<std::array<int, 3>>>& send_faces,
                          const std::vector<int>& stored_of) {
  std::set<int> peer_set;
  for (const auto& m : recv_blocks) peer_set.insert(m.first);
  for (const auto& m : send_blocks) peer_set.insert(m.first);
  const std::vector<int> peers(peer_set.begin(), peer_set.end());
  const int np = static_cast<int>(peers.size());
  auto box_of = [&](int stored, bool ghosts) {
    ExchangeBox e;
    e.block = stored;
    for (int d = 0; d < 3; ++d) {
      const int ng = ghosts ? 0 : grid.ghosts(d);
      e.lo[d] = ng;
      e.hi[d] = grid.extent(d) - ng;
    }
    return e;
  };
  auto strip_of = [&](int stored, const CellRange& r) {
    ExchangeBox e;
    e.block = stored;
    for (int d = 0; d < 3; ++d) e.lo[d] = r.lo[d], e.hi[d] = r.hi[d];
    return e;
  };
  // The face plane of fine block `stored` on side `side` of the coarse one.
  auto face_of = [&](int stored, int dir, int side) {
    ExchangeBox e = box_of(stored, false);
    e.lo[dir] = side ? grid.ghosts(dir) : grid.ghosts(dir) + grid.cells[dir];
    e.hi[dir] = e.lo[dir] + 1;
    return e;
  };
  using Lists = std::vector<std::vector<ExchangeBox>>;
  Lists si(np), ri(np), sc(np), rc(np), sf[3] = {Lists(np), Lists(np), Lists(np)}, rf[3] = {Lists(np), Lists(np), Lists(np)};
  for (int p = 0; p < np; ++p) {
    if (auto it = send_blocks.find(peers[p]); it != send_blocks.end())
      for (const auto& [g, t] : it->second) {
        si[p].push_back(strip_of(stored_of[g], t.box));
        if (t.whole) sc[p].push_back(box_of(stored_of[g], true));
      }
    if (auto it = recv_blocks.find(peers[p]); it != recv_blocks.end())
      for (const auto& [g, t] : it->second) {
        ri[p].push_back(strip_of(stored_of[g], t.box));
        if (t.whole) rc[p].push_back(box_of(stored_of[g], true));
      }
    if (auto it = send_faces.find(peers[p]); it != send_faces.end())
      for (const auto& f : it->second) sf[f[1]][p].push_back(face_of(stored_of[f[0]], f[1], f[2]));
    if (auto it = recv_faces.find(peers[p]); it != recv_faces.end())
      for (const auto& f : it->second) rf[f[1]][p].push_back(face_of(stored_of[f[0]], f[1], f[2]));
  }
  BlockExchange x;
  x.interiors = make_round(peers, si, ri);
  x.coarse_blocks = make_round(peers, sc, rc);
  for (int d = 0; d < 3; ++d) x.fine_faces[d] = make_round(peers, sf[d], rf[d]);
  return x;
}

}  // namespace

void Mesh::rebuild() {
  const auto& leaves = tree_.leaves();
  const int nleaves = tree_.num_leaves();
  boxes_.clear();
  multilevel_ = false;
  for (const auto& loc : leaves) {
    boxes_.push_back(block_box(grid_, loc));
    if (loc.level != leaves.front().level) multilevel_ = true;
  }
  rank_ = Communicator::rank();
  ranks_ = Communicator::size();
  // Every block costs the same (equal cells, every bin everywhere).
  first_ = partition_by_cost(std::vector<double>(nleaves, 1.0), ranks_);
  const int mine_lo = first_[rank_], mine_hi = first_[rank_ + 1], nlocal = mine_hi - mine_lo;
  auto mine = [&](int g) { return g >= mine_lo && g < mine_hi; };

  // What this rank receives (needs of its blocks held elsewhere) and sends
  // (what other ranks' blocks touching its own need of it), per peer, in
  // global slot order.
  std::map<int, std::map<int, BlockTraffic>> recv_blocks, send_blocks;
  std::map<int, std::set<std::array<int, 3>>> recv_faces, send_faces;
  std::set<int> touching;  // other ranks' blocks touching this rank's
  for (int b = mine_lo; b < mine_hi; ++b) {
    const BlockNeeds n = needs_of(tree_, b);
    for (const auto& need : n.blocks)
      if (!mine(need.leaf)) {
        recv_blocks[owner(need.leaf)][need.leaf].add(grid_, need);
        touching.insert(need.leaf);
      }
    for (const auto& f : n.fine_faces)
      if (!mine(f[0])) recv_faces[owner(f[0])].insert(f);
  }
  for (int t : touching) {
    const BlockNeeds n = needs_of(tree_, t);
    for (const auto& need : n.blocks)
      if (mine(need.leaf)) send_blocks[owner(t)][need.leaf].add(grid_, need);
    for (const auto& f : n.fine_faces)
      if (mine(f[0])) send_faces[owner(t)].insert(f);
  }

  stored_.clear();
  for (int g = mine_lo; g < mine_hi; ++g) stored_.push_back(g);
  std::set<int> halo;
  for (const auto& [peer, blocks] : recv_blocks)
    for (const auto& entry : blocks) halo.insert(entry.first);
  stored_.insert(stored_.end(), halo.begin(), halo.end());
  std::vector<int> stored_of(nleaves, -1);
  for (size_t s = 0; s < stored_.size(); ++s) stored_of[stored_[s]] = static_cast<int>(s);
  grid_.nblocks = nlocal;
  grid_.nhalo = static_cast<int>(halo.size());
  std::vector<BlockBox> stored_boxes;
  for (int g : stored_) stored_boxes.push_back(boxes_[g]);
  geometry_ = make_block_geometry(grid_, stored_boxes);

  // Neighbour table: every offset in {-1,0,1}^dim, the block itself included.
  neighbors_.kind = Kokkos::View<int* [27]>("mesh::neighbor_kind", nlocal);
  neighbors_.slot = Kokkos::View<int* [27][8]>("mesh::neighbor_slot", nlocal);
  auto kind = Kokkos::create_mirror_view(neighbors_.kind);
  auto slot = Kokkos::create_mirror_view(neighbors_.slot);
  const int dim = grid_.dim;
  std::vector<CoarseFineFace> faces[3];
  for (int b = 0; b < nlocal; ++b)
    for (int oz = -1; oz <= 1; ++oz)
      for (int oy = -1; oy <= 1; ++oy)
        for (int ox = -1; ox <= 1; ++ox) {
          const int o = offset_index(ox, oy, oz);
          kind(b, o) = kNoNeighbor;
          for (int c = 0; c < 8; ++c) slot(b, o, c) = -1;
          const std::array<int, 3> off = {ox, oy, oz};
          bool valid = true;
          for (int d = dim; d < 3; ++d) valid = valid && off[d] == 0;
          if (!valid) continue;
          if (!ox && !oy && !oz) {
            kind(b, o) = kSameLevel;
            slot(b, o, 0) = b;
            continue;
          }
          const NeighborSet n = tree_.neighbors(stored_[b], off);
          switch (n.kind) {
            case NeighborSet::Kind::Boundary: break;
            case NeighborSet::Kind::SameLevel:
            case NeighborSet::Kind::Coarser:
              kind(b, o) = n.kind == NeighborSet::Kind::SameLevel ? kSameLevel : kCoarser;
              slot(b, o, 0) = stored_of[n.leaves.front()];
              break;
            case NeighborSet::Kind::Finer: {
              kind(b, o) = kFiner;
              for (int f : n.leaves) {
                int c = 0;
                for (int d = 0; d < dim; ++d) c |= static_cast<int>(leaves[f].lx[d] & 1) << d;
                slot(b, o, c) = stored_of[f];
                // Faces (one non-zero offset) carry fluxes to correct.
                int dir = -1, nonzero = 0;
                for (int d = 0; d < dim; ++d)
                  if (off[d]) dir = d, ++nonzero;
                if (nonzero != 1) continue;
                const int side = off[dir] > 0;
                const int half[3] = {dim > 0 ? grid_.cells[0] / 2 : 1, dim > 1 ? grid_.cells[1] / 2 : 1,
                                     dim > 2 ? grid_.cells[2] / 2 : 1};
                int range[3];
                for (int d = 0; d < 3; ++d) range[d] = d == dir || d >= dim ? 1 : half[d];
                for (int t2 = 0; t2 < range[2]; ++t2)
                  for (int t1 = 0; t1 < range[1]; ++t1)
                    for (int t0 = 0; t0 < range[0]; ++t0) {
                      const int t[3] = {t0, t1, t2};
                      CoarseFineFace e;
                      e.coarse = b;
                      e.fine = stored_of[f];
                      e.dir = dir;
                      for (int d = 0; d < 3; ++d) {
                        const int ng = grid_.ghosts(d);
                        if (d == dir) {
                          e.coarse_face[d] = side ? ng + grid_.cells[d] : ng;
                          e.fine_face[d] = side ? ng : ng + grid_.cells[d];
                        } else if (d < dim) {
                          const int child = static_cast<int>(leaves[f].lx[d] & 1);
                          e.coarse_face[d] = ng + child * half[d] + t[d];
                          e.fine_face[d] = ng + 2 * t[d];
                        }
                      }
                      faces[dir].push_back(e);
                    }
              }
              break;
            }
          }
        }
  Kokkos::deep_copy(neighbors_.kind, kind);
  Kokkos::deep_copy(neighbors_.slot, slot);
  for (int d = 0; d < 3; ++d) {
    coarse_fine_[d] = Kokkos::View<CoarseFineFace*>("mesh::coarse_fine_faces", faces[d].size());
    auto h = Kokkos::create_mirror_view(coarse_fine_[d]);
    for (size_t n = 0; n < faces[d].size(); ++n) h(n) = faces[d][n];
    Kokkos::deep_copy(coarse_fine_[d], h);
  }
  exchange_ = build_exchange(grid_, recv_blocks, send_blocks, recv_faces, send_faces, stored_of);
}

}  // namespace grainshock
