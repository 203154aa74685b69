#include "grainshock/mesh/regrid_transfer.hpp"

#include <map>
#include <set>

#include "grainshock/mesh/block_exchange.hpp"
#include "grainshock/parallel/communicator.hpp"

namespace grainshock {

RegridPlan make_regrid_plan(const Mesh& before, const Mesh& now, const std::vector<BlockTree::Origin>& origins) {
  RegridPlan plan;
  const auto& leaves = now.tree().leaves();
  const int dim = now.grid().dim;
  for (size_t n = 0; n < origins.size(); ++n) {
    const auto& o = origins[n];
    switch (o.kind) {
      case BlockTree::Origin::Kind::Same: plan.same.push_back({o.old_leaf, static_cast<int>(n)}); break;
      case BlockTree::Origin::Kind::Refined: {
        ChildPair p;
        p.coarse = o.old_leaf;
        p.fine = static_cast<int>(n);
        for (int d = 0; d < dim; ++d) p.child[d] = static_cast<int>(leaves[n].lx[d] & 1);
        p.r_lower = before.boxes()[o.old_leaf].lower[0];
        p.dr = before.boxes()[o.old_leaf].dx[0];
        plan.refined.push_back(p);
        break;
      }
      case BlockTree::Origin::Kind::Coarsened: {
        const LogicalLocation parent = leaves[n];
        for (int c = 0; c < (1 << dim); ++c) {
          ChildPair p;
          p.coarse = static_cast<int>(n);
          for (int d = 0; d < dim; ++d) p.child[d] = (c >> d) & 1;
          p.fine = before.tree().leaf_index(parent.child(p.child[0], p.child[1], p.child[2]));
          p.r_lower = now.boxes()[n].lower[0];
          p.dr = now.boxes()[n].dx[0];
          plan.coarsened.push_back(p);
        }
        break;
      }
    }
  }
  return plan;
}

LocalRegrid gather_regrid_sources(const FieldView& from, const Mesh& before, const Mesh& now, const RegridPlan& plan) {
  if (!Communicator::parallel()) return {from, plan};
  const int me = Communicator::rank();
  const int old_first = before.first_block(), old_n = before.grid().num_blocks();
  const int new_first = now.first_block(), new_n = now.grid().num_blocks();
  auto new_local = [&](int n) { return n >= new_first && n < new_first + new_n; };
  // (new block, old block) of every entry of the plan.
  std::vector<std::array<int, 2>> uses;
  for (const auto& p : plan.same) uses.push_back({p[1], p[0]});
  for (const auto& p : plan.refined) uses.push_back({p.fine, p.coarse});
  for (const auto& p : plan.coarsened) uses.push_back({p.coarse, p.fine});
  std::map<int, std::set<int>> send, recv;  // peer -> old global slots
  for (const auto& [n, o] : uses) {
    const int to = now.owner(n), held = before.owner(o);
    if (to == held) continue;
    if (held == me) send[to].insert(o);
    if (to == me) recv[held].insert(o);
  }
  std::set<int> peer_set;
  for (const auto& m : send) peer_set.insert(m.first);
  for (const auto& m : recv) peer_set.insert(m.first);
  const std::vector<int> peers(peer_set.begin(), peer_set.end());
  std::vector<std::vector<int>> send_lists(peers.size()), recv_lists(peers.size());
  std::map<int, int> received;  // old global slot -> index in sources
  int next = old_n;
  for (size_t p = 0; p < peers.size(); ++p) {
    for (int o : send[peers[p]]) send_lists[p].push_back(o - old_first);
    for (int o : recv[peers[p]]) {
      recv_lists[p].push_back(next);
      received[o] = next++;
    }
  }
  const BlockGrid& g = before.grid();
  LocalRegrid out;
  out.sources = FieldView(from.label() + "_regrid_sources", next, from.extent(1), from.extent(2), from.extent(3),
                          from.extent(4));
  const auto all = Kokkos::ALL;
  const std::pair<int, int> own(0, old_n);
  Kokkos::deep_copy(Kokkos::subview(out.sources, own, all, all, all, all),
                    Kokkos::subview(from, own, all, all, all, all));
  const int extent[3] = {g.extent(0), g.extent(1), g.extent(2)};
  exchange(whole_block_round(peers, send_lists, recv_lists, extent), from, out.sources, kTagMigration);
  auto source = [&](int o) { return before.owner(o) == me ? o - old_first : received.at(o); };
  for (const auto& p : plan.same)
    if (new_local(p[1])) out.plan.same.push_back({source(p[0]), p[1] - new_first});
  for (ChildPair p : plan.refined)
    if (new_local(p.fine)) {
      p.coarse = source(p.coarse);
      p.fine -= new_first;
      out.plan.refined.push_back(p);
    }
  for (ChildPair p : plan.coarsened)
    if (new_local(p.coarse)) {
      p.fine = source(p.fine);
      p.coarse -= new_first;
      out.plan.coarsened.push_back(p);
    }
  return out;
}

}  // namespace grainshock
