#pragma once
// The block tree of block-structured AMR: a forest of binary (1D), quad (2D)
// or oct (3D) trees over the root grid of blocks (mesh.cells /
// mesh.block_cells per dimension), refined to at most max_level. Every leaf
// is one block of fixed interior size; a leaf at level l covers 2^-l of a
// root block per dimension. The tree keeps 2:1 balance across faces, edges
// and corners (periodic directions wrap), and lists its leaves along the
// Morton (Z-order) curve of the whole index space, the order blocks are
// partitioned over ranks in. Host-side only, replicated on every rank (a few
// thousand blocks: the data lives in the blocks, not here). Knows nothing of
// what the blocks hold.
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace grainshock {

// A block's place: its level and its integer coordinates on that level
// (0 <= lx[d] < root_blocks[d] << level).
struct LogicalLocation {
  int level = 0;
  std::array<std::int64_t, 3> lx = {0, 0, 0};

  bool operator==(const LogicalLocation& o) const { return level == o.level && lx == o.lx; }
  bool operator!=(const LogicalLocation& o) const { return !(*this == o); }
  LogicalLocation parent() const;
  LogicalLocation child(int cx, int cy, int cz) const;
};

// The Morton key of a location: its coordinates scaled to `finest` and bit-
// interleaved (x lowest). Distinct leaves have distinct keys, and sorting by
// key walks the space-filling curve; a parent's key equals its first
// child's.
std::uint64_t morton_key(const LogicalLocation& loc, int dim, int finest);

// What lies across one face, edge or corner of a leaf (offset in {-1,0,1}^dim).
struct NeighborSet {
  enum class Kind { Boundary, SameLevel, Coarser, Finer } kind = Kind::Boundary;
  std::vector<int> leaves;  // leaf indices: one (same level, coarser), several (finer)
};

class BlockTree {
 public:
  BlockTree(int dim, const std::array<int, 3>& root_blocks, const std::array<bool, 3>& periodic, int max_level);

  int dim() const { return dim_; }
  int max_level() const { return max_level_; }
  const std::array<int, 3>& root_blocks() const { return root_; }
  const std::array<bool, 3>& periodic() const { return periodic_; }
  // Leaves in Morton order; a leaf's index is its position here.
  const std::vector<LogicalLocation>& leaves() const { return leaves_; }
  int num_leaves() const { return static_cast<int>(leaves_.size()); }
  int finest_level() const;
  // Index of the leaf at `loc` exactly, or -1.
  int leaf_index(const LogicalLocation& loc) const;
  // Index of the leaf that contains `loc` (at loc's level or coarser), or -1
  // where `loc` is covered by finer leaves (or lies outside the domain).
  int leaf_covering(const LogicalLocation& loc) const;
  // The neighbours of leaf n across offset (ox, oy, oz); offsets beyond dim
  // must be 0.
  NeighborSet neighbors(int n, const std::array<int, 3>& offset) const;

  // One adaptation: flags per leaf, +1 refine, -1 coarsen, 0 keep. Refining
  // beyond max_level is ignored; a set of siblings coarsens only when all of
  // them ask to and the result keeps 2:1 balance; refinement spreads as far
  // as 2:1 balance needs. Returns, per new leaf, where its data comes from.
  struct Origin {
    enum class Kind { Same, Refined, Coarsened } kind;
    int old_leaf;  // Same, Refined: the old leaf; Coarsened: the first old child
  };
  std::vector<Origin> adapt(const std::vector<int>& flags);

  // Replaces the leaves (e.g. from a checkpoint). Throws
  // std::invalid_argument, saying why, unless they tile the domain without
  // overlap, lie within max_level and keep 2:1 balance.
  void set_leaves(const std::vector<LogicalLocation>& leaves);

  // Whether every pair of leaves that touch (faces, edges, corners, across
  // periodic boundaries) differs by at most one level.
  bool is_balanced() const;

 private:
  // Wraps or rejects a location shifted off the domain; false if outside.
  bool wrap(LogicalLocation& loc) const;
  std::uint64_t hash(const LogicalLocation& loc) const;
  void rebuild_index();
  void refine_leaf(std::vector<LogicalLocation>& out, const LogicalLocation& loc) const;
  // Highest level of the leaves touching the region of `loc` across offset.
  int max_level_across(const LogicalLocation& loc, const std::array<int, 3>& offset) const;

  int dim_;
  std::array<int, 3> root_;
  std::array<bool, 3> periodic_;
  int max_level_;
  std::vector<LogicalLocation> leaves_;
  std::unordered_map<std::uint64_t, int> index_;  // hash(location) -> leaf index
};

// Contiguous ranges of leaves (in Morton order) per rank with about equal
// summed cost: rank r owns leaves [first[r], first[r + 1]).
std::vector<int> partition_by_cost(const std::vector<double>& cost, int ranks);

}  // namespace grainshock
