#pragma once
// Iteration policies over (block, k, j, i) ranges of the block storage.
// On host back ends each tile is a whole i-row, so the innermost loop runs
// over contiguous memory (Kokkos' default host tile is 2 per dimension,
// which breaks rows apart and costs ~2x); device back ends keep Kokkos'
// own tiling.
#include <Kokkos_Core.hpp>
#include <algorithm>
#include <string>
#include <type_traits>

#include "grainshock/mesh/block_grid.hpp"

namespace grainshock {

using CellPolicy = Kokkos::MDRangePolicy<Kokkos::Rank<4, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;

constexpr bool kHostCells = std::is_same<Kokkos::DefaultExecutionSpace::memory_space, Kokkos::HostSpace>::value;

// A (block, k, j, i) box of the storage: [lo, hi).
struct CellRange {
  int lo[4], hi[4];
};

inline CellPolicy cell_policy(const CellRange& r) {
  const int* lo = r.lo;
  const int* hi = r.hi;
  if (kHostCells)
    return CellPolicy({lo[0], lo[1], lo[2], lo[3]}, {hi[0], hi[1], hi[2], hi[3]}, {1, 1, 1, hi[3] - lo[3]});
  return CellPolicy({lo[0], lo[1], lo[2], lo[3]}, {hi[0], hi[1], hi[2], hi[3]});
}

inline CellPolicy cell_policy(const int lo[4], const int hi[4]) {
  CellRange r;
  for (int a = 0; a < 4; ++a) {
    r.lo[a] = lo[a];
    r.hi[a] = hi[a];
  }
  return cell_policy(r);
}

// Every cell of every block, ghosts included.
inline CellRange all_cell_range(const BlockGrid& g) {
  return CellRange{{0, 0, 0, 0}, {g.num_blocks(), g.extent(2), g.extent(1), g.extent(0)}};
}
inline CellPolicy all_cells(const BlockGrid& g) { return cell_policy(all_cell_range(g)); }

// Interior cells of every block; `extra[d]` widens the upper end along d
// (1 along the normal gives every face of the interior).
inline CellRange interior_range(const BlockGrid& g, const int extra[3] = nullptr) {
  const int e0 = extra ? extra[0] : 0, e1 = extra ? extra[1] : 0, e2 = extra ? extra[2] : 0;
  return CellRange{{0, g.ghosts(2), g.ghosts(1), g.ghosts(0)},
                   {g.num_blocks(), g.ghosts(2) + g.cells[2] + e2, g.ghosts(1) + g.cells[1] + e1,
                    g.ghosts(0) + g.cells[0] + e0}};
}
inline CellPolicy interior_cells(const BlockGrid& g, const int extra[3] = nullptr) {
  return cell_policy(interior_range(g, extra));
}

// The ghost cells of every block as 2*dim disjoint slabs: along x the two
// full-width slabs, along y those within the interior's x range, along z
// those within its x and y range. Returns the number of slabs.
inline int ghost_slabs(const BlockGrid& g, CellRange slabs[6]) {
  int n = 0;
  for (int d = 0; d < g.dim; ++d)
    for (int side = 0; side < 2; ++side) {
      CellRange r = all_cell_range(g);
      const int a = 3 - d;  // the range's index of direction d
      r.lo[a] = side ? g.ghosts(d) + g.cells[d] : 0;
      r.hi[a] = side ? g.extent(d) : g.ghosts(d);
      for (int e = 0; e < d; ++e) {
        r.lo[3 - e] = g.ghosts(e);
        r.hi[3 - e] = g.ghosts(e) + g.cells[e];
      }
      slabs[n++] = r;
    }
  return n;
}

// Faces normal to dir of the interior: one more than the cells along dir.
inline CellRange interior_face_range(const BlockGrid& g, int dir) {
  const int extra[3] = {dir == 0, dir == 1, dir == 2};
  return interior_range(g, extra);
}
inline CellPolicy interior_faces(const BlockGrid& g, int dir) { return cell_policy(interior_face_range(g, dir)); }

// On the host, the rows (b, k, j) of a range in parallel, each an `omp simd`
// loop over i, so that a functor written per cell runs on the CPU's vector
// lanes. The functor must write only at its own (b, k, j, i) and may read
// anything the loop does not write. Each task takes kRowsPerTask rows with
// one local copy of the functor: in a local its views' pointers and strides
// stay in registers (a store through a double* could otherwise change them,
// and the vectoriser gives up), and a View copy costs ~30 ns, too much for
// every 32-cell row.
constexpr int kRowsPerTask = 8;

#if defined(_OPENMP)
#define GS_VECTOR_LOOP _Pragma("omp simd")
#elif defined(__clang__)
#define GS_VECTOR_LOOP _Pragma("clang loop vectorize(enable)")
#elif defined(__GNUC__)
#define GS_VECTOR_LOOP _Pragma("GCC ivdep")
#else
#define GS_VECTOR_LOOP
#endif

template <class F>
struct VectorisedRows {
  F f;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int k, const int task) const {
    const F local = f;
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j) {
      GS_VECTOR_LOOP
      for (int i = ilo; i < ihi; ++i) local(b, k, j, i);
    }
  }
};

// As VectorisedRows, but with no scalar remainder: each row runs in chunks
// of kLaneChunk cells, each chunk one `omp simd` loop of fixed trip count
// (a multiple of any vector width, so the vectoriser leaves no scalar
// iterations), and the lanes of a row's last chunk that fall past its end
// repeat its last cell. Every cell is then computed by the same vector
// code wherever it sits in its row, which a functor calling libmvec
// (core/vector_math.hpp) needs for its results not to depend on the block
// and rank decomposition. The repeated lanes write the last cell's values
// once more, so the functor must not read what it writes.
constexpr int kLaneChunk = 8;

template <class F>
struct VectorisedWholeRows {
  F f;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int k, const int task) const {
    const F local = f;
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    const int last = ihi - 1;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j)
      for (int i0 = ilo; i0 < ihi; i0 += kLaneChunk) {
        GS_VECTOR_LOOP
        for (int l = 0; l < kLaneChunk; ++l) local(b, k, j, std::min(i0 + l, last));
      }
  }
};

inline int row_tasks(const CellRange& r) { return (r.hi[2] - r.lo[2] + kRowsPerTask - 1) / kRowsPerTask; }

// `f` over every cell of `r`: on the host the rows of `r` in tasks of
// kRowsPerTask, each task run by Rows<F> (VectorisedRows, VectorisedWholeRows,
// RowChunks); on devices one cell per thread, with Kokkos' own tiling.
template <template <class> class Rows, class F>
void parallel_for_rows(const std::string& name, const CellRange& r, const F& f) {
  if constexpr (kHostCells) {
    using Tasks = Kokkos::MDRangePolicy<Kokkos::Rank<3, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;
    Kokkos::parallel_for(name, Tasks({r.lo[0], r.lo[1], 0}, {r.hi[0], r.hi[1], row_tasks(r)}, {1, 1, 1}),
                         Rows<F>{f, r.lo[2], r.hi[2], r.lo[3], r.hi[3]});
  } else {
    Kokkos::parallel_for(name, cell_policy(r), f);
  }
}

// `f` over every cell of `r`, vectorised rows on the host.
template <class F>
void parallel_for_vectorised(const std::string& name, const CellRange& r, const F& f) {
  parallel_for_rows<VectorisedRows>(name, r, f);
}

// `f` over every cell of `r`, every cell on a vector lane on the host.
template <class F>
void parallel_for_vectorised_whole_rows(const std::string& name, const CellRange& r, const F& f) {
  parallel_for_rows<VectorisedWholeRows>(name, r, f);
}

// On the host, f.chunk(b, k, j, i0, ihi) for each chunk [i0, i0 +
// kLaneChunk) of each row (clipped at ihi), the rows taken as in
// parallel_for_vectorised; for a functor that puts part of its work on the
// vector lanes itself and does the rest cell by cell. f per cell on devices.
template <class F>
struct RowChunks {
  F f;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int k, const int task) const {
    const F local = f;
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j)
      for (int i0 = ilo; i0 < ihi; i0 += kLaneChunk) local.chunk(b, k, j, i0, ihi);
  }
};

template <class F>
void parallel_for_row_chunks(const std::string& name, const CellRange& r, const F& f) {
  parallel_for_rows<RowChunks>(name, r, f);
}

// The largest f(b, k, j, i) over `r` (f returns a double), vectorised rows
// on the host; 0 for an empty range.
template <class F>
struct VectorisedRowMax {
  F f;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int k, const int task, double& m) const {
    const F local = f;
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    double most = m;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j) {
#if defined(_OPENMP)
#pragma omp simd reduction(max : most)
#endif
      for (int i = ilo; i < ihi; ++i) {
        const double v = local(b, k, j, i);
        most = v > most ? v : most;
      }
    }
    m = most;
  }
};

template <class F>
struct CellMax {
  F f;
  KOKKOS_INLINE_FUNCTION void operator()(const int b, const int k, const int j, const int i, double& m) const {
    const double v = f(b, k, j, i);
    if (v > m) m = v;
  }
};

template <class F>
double parallel_max_vectorised(const std::string& name, const CellRange& r, const F& f) {
  double most = 0;
  if constexpr (kHostCells) {
    using Tasks = Kokkos::MDRangePolicy<Kokkos::Rank<3, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;
    Kokkos::parallel_reduce(name, Tasks({r.lo[0], r.lo[1], 0}, {r.hi[0], r.hi[1], row_tasks(r)}, {1, 1, 1}),
                            VectorisedRowMax<F>{f, r.lo[2], r.hi[2], r.lo[3], r.hi[3]}, Kokkos::Max<double>(most));
  } else {
    Kokkos::parallel_reduce(name, cell_policy(r), CellMax<F>{f}, Kokkos::Max<double>(most));
  }
  return most;
}

// The same for a functor f(b, c, k, j, i) of one component c < ncomp: the
// rows (b, c, k, j) in parallel.
template <class F>
struct VectorisedComponentRows {
  F f;
  int jlo, jhi, ilo, ihi;
  void operator()(const int b, const int c, const int k, const int task) const {
    const F local = f;
    const int j_end = jlo + (task + 1) * kRowsPerTask < jhi ? jlo + (task + 1) * kRowsPerTask : jhi;
    for (int j = jlo + task * kRowsPerTask; j < j_end; ++j) {
      GS_VECTOR_LOOP
      for (int i = ilo; i < ihi; ++i) local(b, c, k, j, i);
    }
  }
};

template <class F>
void parallel_for_components(const std::string& name, const CellRange& r, const int ncomp, const F& f) {
  if constexpr (kHostCells) {
    using Tasks = Kokkos::MDRangePolicy<Kokkos::Rank<4, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;
    Kokkos::parallel_for(name,
                         Tasks({r.lo[0], 0, r.lo[1], 0}, {r.hi[0], ncomp, r.hi[1], row_tasks(r)}, {1, 1, 1, 1}),
                         VectorisedComponentRows<F>{f, r.lo[2], r.hi[2], r.lo[3], r.hi[3]});
  } else {
    using Cells = Kokkos::MDRangePolicy<Kokkos::Rank<5, Kokkos::Iterate::Right, Kokkos::Iterate::Right>>;
    Kokkos::parallel_for(name, Cells({r.lo[0], 0, r.lo[1], r.lo[2], r.lo[3]}, {r.hi[0], ncomp, r.hi[1], r.hi[2], r.hi[3]}),
                         f);
  }
}

}  // namespace grainshock
