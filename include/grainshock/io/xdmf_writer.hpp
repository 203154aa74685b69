#pragma once
// XDMF index of the HDF5 outputs so ParaView/VisIt open a run as a time
// series of block grids. Rewritten atomically after each output.
//
// Layout: a temporal collection (one `Time` per output) of spatial
// collections, one Uniform grid per block (AMR-ready), each a 3DCoRectMesh
// with ORIGIN_DXDYDZ in z y x order, so the data lies along x, in the x-y
// plane, or in x-y-z. Inactive directions are thin: one cell (2D), or 1/40
// of the domain length and at least a cell (1D, so the default camera shows
// a ribbon rather than a sub-pixel line). Per grid: a Grid-centred `level`
// attribute (the block's refinement level, /blocks/level[b]) and one Cell
// attribute per field, the block's slice of /fields/<name> (block, k, j, i).
//
// Each slice is a `Type="HyperSlab"` DataItem whose children are the
// selection and the whole dataset (what the legacy XDMFReader reads) and
// whose own text is the same selection in Xdmf3's inline form
// `file.h5:/fields/<name>|start:stride:count:dims` (what Xdmf3ReaderS/T in
// ParaView 5.11 read: they never type a HyperSlab/ItemType item, and skip it
// as "unrecognized array type [None]"). tests/paraview/ checks all three.
#include <string>
#include <vector>

#include "grainshock/io/snapshot.hpp"

namespace grainshock {

class XdmfIndex {
 public:
  explicit XdmfIndex(std::string path, std::vector<std::string> entries = {})
      : path_(std::move(path)), entries_(std::move(entries)) {}
  const std::vector<std::string>& entries() const { return entries_; }
  // `h5_name`: file name relative to the XDMF file's directory.
  void add(const std::string& h5_name, const Snapshot& snap);

 private:
  std::string path_;
  std::vector<std::string> entries_;  // one temporal entry per output
};

}  // namespace grainshock
