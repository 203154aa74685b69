#include "grainshock/mesh/block_tree.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace grainshock {

namespace {

// Bits per coordinate in the location hash (level in the top 6 bits).
constexpr int kHashBitsX = 20, kHashBitsYZ = 19;

// Offsets in {-1,0,1}^dim without the zero offset.
std::vector<std::array<int, 3>> all_offsets(int dim) {
  std::vector<std::array<int, 3>> out;
  for (int oz = dim > 2 ? -1 : 0; oz <= (dim > 2 ? 1 : 0); ++oz)
    for (int oy = dim > 1 ? -1 : 0; oy <= (dim > 1 ? 1 : 0); ++oy)
      for (int ox = -1; ox <= 1; ++ox)
        if (ox || oy || oz) out.push_back({ox, oy, oz});
  return out;
}

}  // namespace

LogicalLocation LogicalLocation::parent() const {
  LogicalLocation p;
  p.level = level - 1;
  for (int d = 0; d < 3; ++d) p.lx[d] = lx[d] >> 1;
  return p;
}

LogicalLocation LogicalLocation::child(int cx, int cy, int cz) const {
  LogicalLocation c;
  c.level = level + 1;
  const int ci[3] = {cx, cy, cz};
  for (int d = 0; d < 3; ++d) c.lx[d] = 2 * lx[d] + ci[d];
  return c;
}

std::uint64_t morton_key(const LogicalLocation& loc, int dim, int finest) {
  const int bits = kHashBitsX + 1;  // every coordinate is below 2^20 (checked at construction)
  std::uint64_t key = 0;
  for (int b = 0; b < bits; ++b)
    for (int d = 0; d < dim; ++d) {
      const std::uint64_t c = static_cast<std::uint64_t>(loc.lx[d]) << (finest - loc.level);
      key |= ((c >> b) & 1ull) << (b * dim + d);
    }
  return key;
}

BlockTree::BlockTree(int dim, const std::array<int, 3>& root_blocks, const std::array<bool, 3>& periodic,
                     int max_level)
    : dim_(dim), root_(root_blocks), periodic_(periodic), max_level_(max_level) {
  if (dim < 1 || dim > 3) throw std::invalid_argument("BlockTree: dim must be 1, 2 or 3");
  if (max_level < 0 || max_level > 20) throw std::invalid_argument("BlockTree: max_level must be in [0, 20]");
  for (int d = 0; d < 3; ++d) {
    if (d >= dim) root_[d] = 1, periodic_[d] = false;
    const int bits = d == 0 ? kHashBitsX : kHashBitsYZ;
    if (root_[d] < 1 || (static_cast<std::int64_t>(root_[d]) << max_level) >= (std::int64_t{1} << bits))
      throw std::invalid_argument("BlockTree: root blocks x 2^max_level along dimension " + std::to_string(d) +
                                  " must be at least 1 and below 2^" + std::to_string(bits));
  }
  // Coordinates below 2^20 also fit the Morton key (21 bits per coordinate in 3D).
  for (int z = 0; z < root_[2]; ++z)
    for (int y = 0; y < root_[1]; ++y)
      for (int x = 0; x < root_[0]; ++x) {
        LogicalLocation loc;
        loc.lx = {x, y, z};
        leaves_.push_back(loc);
      }
  rebuild_index();
}

std::uint64_t BlockTree::hash(const LogicalLocation& loc) const {
  return (static_cast<std::uint64_t>(loc.level) << (kHashBitsX + 2 * kHashBitsYZ)) |
         (static_cast<std::uint64_t>(loc.lx[0]) << (2 * kHashBitsYZ)) |
         (static_cast<std::uint64_t>(loc.lx[1]) << kHashBitsYZ) | static_cast<std::uint64_t>(loc.lx[2]);
}

void BlockTree::rebuild_index() {
  const int finest = max_level_;
  std::vector<std::pair<std::uint64_t, LogicalLocation>> keyed;
  keyed.reserve(leaves_.size());
  for (const auto& l : leaves_) keyed.emplace_back(morton_key(l, dim_, finest), l);
  std::sort(keyed.begin(), keyed.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  index_.clear();
  for (size_t n = 0; n < keyed.size(); ++n) {
    leaves_[n] = keyed[n].second;
    index_[hash(leaves_[n])] = static_cast<int>(n);
  }
}

int BlockTree::finest_level() const {
  int f = 0;
  for (const auto& l : leaves_) f = std::max(f, l.level);
  return f;
}

int BlockTree::leaf_index(const LogicalLocation& loc) const {
  const auto it = index_.find(hash(loc));
  return it == index_.end() ? -1 : it->second;
}

bool BlockTree::wrap(LogicalLocation& loc) const {
  for (int d = 0; d < dim_; ++d) {
    const std::int64_t n = static_cast<std::int64_t>(root_[d]) << loc.level;
    if (loc.lx[d] >= 0 && loc.lx[d] < n) continue;
    if (!periodic_[d]) return false;
    loc.lx[d] = ((loc.lx[d] % n) + n) % n;
  }
  return true;
}

int BlockTree::leaf_covering(const LogicalLocation& loc) const {
  LogicalLocation l = loc;
  for (;;) {
    const int n = leaf_index(l);
    if (n >= 0) return n;
    if (l.level == 0) return -1;
    l = l.parent();
  }
}

namespace {

// The children of `region` that touch the block it neighbours across
// `offset`: along d, offset +1 -> the low child, -1 -> the high child, 0 ->
// both.
std::vector<LogicalLocation> touching_children(const LogicalLocation& region, const std::array<int, 3>& offset,
                                               int dim) {
  std::vector<LogicalLocation> out;
  for (int cz = 0; cz < (dim > 2 ? 2 : 1); ++cz)
    for (int cy = 0; cy < (dim > 1 ? 2 : 1); ++cy)
      for (int cx = 0; cx < 2; ++cx) {
        const int c[3] = {cx, cy, cz};
        bool touches = true;
        for (int d = 0; d < dim; ++d)
          if ((offset[d] == 1 && c[d] != 0) || (offset[d] == -1 && c[d] != 1)) touches = false;
        if (touches) out.push_back(region.child(cx, cy, cz));
      }
  return out;
}

}  // namespace

NeighborSet BlockTree::neighbors(int n, const std::array<int, 3>& offset) const {
  NeighborSet out;
  LogicalLocation nb = leaves_.at(n);
  for (int d = 0; d < dim_; ++d) nb.lx[d] += offset[d];
  if (!wrap(nb)) return out;
  const int cover = leaf_covering(nb);
  if (cover >= 0) {
    out.kind = leaves_[cover].level == nb.level ? NeighborSet::Kind::SameLevel : NeighborSet::Kind::Coarser;
    out.leaves.push_back(cover);
    return out;
  }
  out.kind = NeighborSet::Kind::Finer;
  std::vector<LogicalLocation> todo = {nb};
  while (!todo.empty()) {
    const LogicalLocation r = todo.back();
    todo.pop_back();
    for (const auto& c : touching_children(r, offset, dim_)) {
      const int leaf = leaf_index(c);
      if (leaf >= 0)
        out.leaves.push_back(leaf);
      else if (c.level < max_level_)
        todo.push_back(c);
    }
  }
  std::sort(out.leaves.begin(), out.leaves.end());
  return out;
}

int BlockTree::max_level_across(const LogicalLocation& loc, const std::array<int, 3>& offset) const {
  LogicalLocation nb = loc;
  for (int d = 0; d < dim_; ++d) nb.lx[d] += offset[d];
  if (!wrap(nb)) return -1;
  const int cover = leaf_covering(nb);
  if (cover >= 0) return leaves_[cover].level;
  int finest = -1;
  std::vector<LogicalLocation> todo = {nb};
  while (!todo.empty()) {
    const LogicalLocation r = todo.back();
    todo.pop_back();
    for (const auto& c : touching_children(r, offset, dim_)) {
      if (leaf_index(c) >= 0)
        finest = std::max(finest, c.level);
      else if (c.level < max_level_)
        todo.push_back(c);
    }
  }
  return finest;
}

bool BlockTree::is_balanced() const {
  const auto offsets = all_offsets(dim_);
  for (const auto& l : leaves_)
    for (const auto& o : offsets)
      if (max_level_across(l, o) > l.level + 1) return false;
  return true;
}

void BlockTree::refine_leaf(std::vector<LogicalLocation>& out, const LogicalLocation& loc) const {
  for (int cz = 0; cz < (dim_ > 2 ? 2 : 1); ++cz)
    for (int cy = 0; cy < (dim_ > 1 ? 2 : 1); ++cy)
      for (int cx = 0; cx < 2; ++cx) out.push_back(loc.child(cx, cy, cz));
}

std::vector<BlockTree::Origin> BlockTree::adapt(const std::vector<int>& flags) {
  if (static_cast<int>(flags.size()) != num_leaves())
    throw std::invalid_argument("BlockTree::adapt: one flag per leaf expected");
  const int nchild = 1 << dim_;
  const auto offsets = all_offsets(dim_);
  // Old leaf of every current leaf (before coarsening, leaves only ever split).
  std::vector<int> source(leaves_.size());
  std::iota(source.begin(), source.end(), 0);
  std::vector<char> refined_from(leaves_.size(), 0);
  // Refinement, then as much more as 2:1 balance needs (each old leaf splits
  // at most once: the input is balanced, so no neighbour is two levels finer
  // than a new child).
  std::vector<char> split(leaves_.size(), 0);
  for (int n = 0; n < num_leaves(); ++n) split[n] = flags[n] > 0 && leaves_[n].level < max_level_;
  for (;;) {
    std::vector<LogicalLocation> next;
    std::vector<int> next_source;
    std::vector<char> next_refined;
    bool any = false;
    for (int n = 0; n < num_leaves(); ++n) {
      if (split[n]) {
        any = true;
        const size_t before = next.size();
        refine_leaf(next, leaves_[n]);
        next_source.insert(next_source.end(), next.size() - before, source[n]);
        next_refined.insert(next_refined.end(), next.size() - before, 1);
      } else {
        next.push_back(leaves_[n]);
        next_source.push_back(source[n]);
        next_refined.push_back(refined_from[n]);
      }
    }
    if (!any) break;
    // Keep source/refined in step with the Morton re-sort of rebuild_index.
    std::vector<std::pair<std::uint64_t, int>> order(next.size());
    for (size_t m = 0; m < next.size(); ++m) order[m] = {morton_key(next[m], dim_, max_level_), static_cast<int>(m)};
    std::sort(order.begin(), order.end());
    leaves_.resize(next.size());
    source.resize(next.size());
    refined_from.resize(next.size());
    for (size_t m = 0; m < next.size(); ++m) {
      leaves_[m] = next[order[m].second];
      source[m] = next_source[order[m].second];
      refined_from[m] = next_refined[order[m].second];
    }
    index_.clear();
    for (size_t m = 0; m < leaves_.size(); ++m) index_[hash(leaves_[m])] = static_cast<int>(m);
    split.assign(leaves_.size(), 0);
    for (int m = 0; m < num_leaves(); ++m)
      for (const auto& o : offsets)
        if (max_level_across(leaves_[m], o) > leaves_[m].level + 1) split[m] = 1;
  }
  // Coarsening: a complete set of unrefined siblings all flagged -1, whose
  // parent would have no neighbour more than one level finer (checked on the
  // tree before any merge: merging only lowers levels, so it stays true).
  std::vector<Origin> origin;
  std::vector<LogicalLocation> next;
  for (int n = 0; n < num_leaves();) {
    const LogicalLocation& l = leaves_[n];
    bool merge = false;
    if (l.level > 0 && !refined_from[n] && n + nchild <= num_leaves()) {
      const LogicalLocation p = l.parent();
      merge = p.child(0, 0, 0) == l;
      for (int c = 0; merge && c < nchild; ++c) {
        const int m = n + c;
        merge = leaves_[m].level == l.level && leaves_[m].parent() == p && !refined_from[m] && flags[source[m]] < 0;
      }
      for (size_t o = 0; merge && o < offsets.size(); ++o)
        if (max_level_across(p, offsets[o]) > p.level + 1) merge = false;
      if (merge) {
        next.push_back(p);
        origin.push_back({Origin::Kind::Coarsened, source[n]});
        n += nchild;
      }
    }
    if (!merge) {
      next.push_back(l);
      origin.push_back({refined_from[n] ? Origin::Kind::Refined : Origin::Kind::Same, source[n]});
      ++n;
    }
  }
  // Siblings are contiguous on the Morton curve and their parent takes the
  // first child's key, so `next` is already in Morton order.
  leaves_ = next;
  index_.clear();
  for (size_t m = 0; m < leaves_.size(); ++m) index_[hash(leaves_[m])] = static_cast<int>(m);
  return origin;
}

void BlockTree::set_leaves(const std::vector<LogicalLocation>& leaves) {
  // Volumes in units of a cell of max_level: the leaves must add up to the
  // domain, and none may lie inside another.
  unsigned long long volume = 0, domain = 1;
  for (int d = 0; d < dim_; ++d) domain *= static_cast<unsigned long long>(root_[d]) << max_level_;
  for (const auto& l : leaves) {
    if (l.level < 0 || l.level > max_level_)
      throw std::invalid_argument("a block on level " + std::to_string(l.level) + ", beyond max_level " +
                                  std::to_string(max_level_));
    for (int d = 0; d < 3; ++d)
      if (l.lx[d] < 0 || (d < dim_ ? l.lx[d] >= (static_cast<std::int64_t>(root_[d]) << l.level) : l.lx[d] != 0))
        throw std::invalid_argument("a block outside the domain (level " + std::to_string(l.level) + ")");
    unsigned long long v = 1;
    for (int d = 0; d < dim_; ++d) v <<= (max_level_ - l.level);
    volume += v;
  }
  const auto saved = leaves_;
  leaves_ = leaves;
  rebuild_index();
  bool overlap = leaves_.size() != index_.size();
  for (const auto& l : leaves_)
    for (LogicalLocation p = l; !overlap && p.level > 0;) {
      p = p.parent();
      overlap = leaf_index(p) >= 0;
    }
  const char* why = overlap ? "blocks overlap" : volume != domain ? "the blocks do not cover the domain"
                                            : !is_balanced() ? "blocks that touch differ by more than one level"
                                                             : nullptr;
  if (why) {
    leaves_ = saved;
    rebuild_index();
    throw std::invalid_argument(why);
  }
}

std::vector<int> partition_by_cost(const std::vector<double>& cost, int ranks) {
  if (ranks < 1) throw std::invalid_argument("partition_by_cost: ranks must be >= 1");
  const int n = static_cast<int>(cost.size());
  std::vector<double> prefix(n + 1, 0.0);
  for (int i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + cost[i];
  std::vector<int> first(ranks + 1, n);
  first[0] = 0;
  for (int r = 1; r < ranks; ++r) {
    const double target = prefix[n] * r / ranks;
    // The split nearest the target, leaving every earlier rank at least one
    // leaf and every later one at least one where there are enough leaves.
    int s = static_cast<int>(std::lower_bound(prefix.begin(), prefix.end(), target) - prefix.begin());
    if (s > 0 && target - prefix[s - 1] < prefix[s] - target) --s;
    const int lo = std::min(first[r - 1] + 1, n), hi = std::max(lo, n - (ranks - r));
    first[r] = std::clamp(s, lo, hi);
  }
  return first;
}

}  // namespace grainshock
