#include "grainshock/io/xdmf_writer.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "grainshock/core/error.hpp"
#include "grainshock/io/durable_file.hpp"

namespace grainshock {

namespace {

// File names go into attribute values and element text.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

// One selection out of an HDF5 dataset, written so that all of ParaView's
// XDMF readers read it (see the header): `Type="HyperSlab"` with the
// selection and the whole dataset as children (XDMFReader), and the same
// selection as the item's own text in Xdmf3's `file:/path|start:stride:count:dims`
// form (Xdmf3ReaderS/T, which read a `Format="HDF"` item when it has no
// `ItemType`). Arguments are in the dataset's (slowest-first) order.
void hyperslab_xml(std::ostringstream& x, const std::string& indent, const std::string& h5, const std::string& dataset,
                   const std::vector<long>& start, const std::vector<long>& count, const std::vector<long>& shape,
                   const char* number_type, int precision) {
  auto joined = [](const std::vector<long>& v) {
    std::string s;
    for (size_t i = 0; i < v.size(); ++i) s += (i ? " " : "") + std::to_string(v[i]);
    return s;
  };
  const std::vector<long> stride(start.size(), 1);
  std::vector<long> selected;  // the item's shape: the selection without the block axis
  for (size_t i = 1; i < count.size(); ++i) selected.push_back(count[i]);
  if (selected.empty()) selected.push_back(1);
  const std::string type = std::string("NumberType=\"") + number_type + "\" Precision=\"" + std::to_string(precision) +
                           "\"";
  x << indent << "<DataItem Type=\"HyperSlab\" Dimensions=\"" << joined(selected) << "\" " << type
    << " Format=\"HDF\">" << h5 << ":" << dataset << "|" << joined(start) << ":" << joined(stride) << ":"
    << joined(count) << ":" << joined(shape) << "\n"
    << indent << "  <DataItem Dimensions=\"3 " << start.size() << "\" NumberType=\"Int\" Format=\"XML\">"
    << joined(start) << " " << joined(stride) << " " << joined(count) << "</DataItem>\n"
    << indent << "  <DataItem Dimensions=\"" << joined(shape) << "\" " << type << " Format=\"HDF\">" << h5 << ":"
    << dataset << "</DataItem>\n"
    << indent << "</DataItem>\n";
}

// Thickness of the inactive directions of a 1D or 2D run. 2D: one cell
// (the default camera looks along z). 1D: a ribbon 1/40 of the domain long,
// at least one cell, which the default camera shows however many cells the
// run has (a one-cell-thick strip of 300+ cells is under a pixel high).
double inactive_thickness(const Snapshot& s) {
  const BlockGrid& g = s.grid;
  double cell = g.dx[0];
  for (int d = 0; d < g.dim; ++d)
    for (const auto& box : s.boxes) cell = std::min(cell, box.dx[d]);
  return g.dim == 1 ? std::max(cell, (g.upper[0] - g.lower[0]) / 40.0) : cell;
}

// One block as a 3D grid, thin in the inactive directions, so mesh x, y, z
// land on ParaView's X, Y, Z.
std::string block_grid_xml(const std::string& h5, const Snapshot& s, int b) {
  const BlockGrid& g = s.grid;
  const BlockBox& box = s.boxes[b];
  const double thin = inactive_thickness(s);
  double origin[3], dx[3];
  for (int d = 0; d < 3; ++d) {
    origin[d] = d < g.dim ? box.lower[d] : g.lower[d];
    dx[d] = d < g.dim ? box.dx[d] : thin;
  }
  const long nb = g.num_blocks();
  const long nz = g.cells[2], ny = g.cells[1], nx = g.cells[0];
  std::ostringstream x;
  x.precision(17);
  x << "      <Grid Name=\"block" << b << "\" GridType=\"Uniform\">\n"
    << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << nz + 1 << " " << ny + 1 << " " << nx + 1
    << "\"/>\n"
    << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
    << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << origin[2] << " "
    << origin[1] << " " << origin[0] << "</DataItem>\n"
    << "          <DataItem Dimensions=\"3\" NumberType=\"Float\" Precision=\"8\" Format=\"XML\">" << dx[2] << " "
    << dx[1] << " " << dx[0] << "</DataItem>\n"
    << "        </Geometry>\n";
  // Refinement level of the block, from the HDF5 file (field data in ParaView).
  x << "        <Attribute Name=\"level\" AttributeType=\"Scalar\" Center=\"Grid\">\n";
  hyperslab_xml(x, "          ", h5, "/blocks/level", {b}, {1}, {nb}, "Int", 4);
  x << "        </Attribute>\n";
  for (const auto& name : s.names) {
    const std::string n = xml_escaped(name);
    x << "        <Attribute Name=\"" << n << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n";
    hyperslab_xml(x, "          ", h5, "/fields/" + n, {b, 0, 0, 0}, {1, nz, ny, nx}, {nb, nz, ny, nx}, "Float", 8);
    x << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
  return x.str();
}

}  // namespace

void XdmfIndex::add(const std::string& h5_name, const Snapshot& snap) {
  if (h5_name.find_first_of(":|") != std::string::npos)
    throw RunError("XDMF index: output file name '" + h5_name + "' contains ':' or '|', which XDMF cannot reference");
  std::ostringstream e;
  e.precision(17);
  e << "    <Grid Name=\"" << xml_escaped(h5_name) << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
    << "      <Time Value=\"" << snap.time << "\"/>\n";
  for (int b = 0; b < snap.grid.num_blocks(); ++b) e << block_grid_xml(xml_escaped(h5_name), snap, b);
  e << "    </Grid>\n";
  entries_.push_back(e.str());

  std::ostringstream out;
  out << "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n<Xdmf Version=\"3.0\">\n  <Domain>\n"
      << "  <Grid Name=\"TimeSeries\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (const auto& entry : entries_) out << entry;
  out << "  </Grid>\n  </Domain>\n</Xdmf>\n";
  write_file_durably(path_, out.str(), "XDMF index");
}

}  // namespace grainshock
