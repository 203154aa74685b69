#include "grainshock/io/xdmf_writer.hpp"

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

// Geometry of one block in XDMF's slowest-first order (z y x).
std::string block_grid_xml(const std::string& h5, const Snapshot& s, int b) {
  const BlockGrid& g = s.grid;
  int bc[3];
  g.block_coords(b, bc);
  double origin[3], dx[3];
  for (int d = 0; d < 3; ++d) {
    origin[d] = d < g.dim ? g.lower[d] + bc[d] * g.cells[d] * g.dx[d] : 0.0;
    dx[d] = d < g.dim ? g.dx[d] : g.dx[0];
  }
  const int nb = g.num_blocks();
  std::ostringstream x;
  x.precision(17);
  const bool three = g.dim == 3;
  x << "      <Grid Name=\"block" << b << "\" GridType=\"Uniform\">\n";
  if (three) {
    x << "        <Topology TopologyType=\"3DCoRectMesh\" Dimensions=\"" << g.cells[2] + 1 << " " << g.cells[1] + 1
      << " " << g.cells[0] + 1 << "\"/>\n"
      << "        <Geometry GeometryType=\"ORIGIN_DXDYDZ\">\n"
      << "          <DataItem Dimensions=\"3\" Format=\"XML\">" << origin[2] << " " << origin[1] << " " << origin[0]
      << "</DataItem>\n"
      << "          <DataItem Dimensions=\"3\" Format=\"XML\">" << dx[2] << " " << dx[1] << " " << dx[0]
      << "</DataItem>\n";
  } else {
    // 1D runs are shown as a strip one cell thick.
    x << "        <Topology TopologyType=\"2DCoRectMesh\" Dimensions=\"" << g.cells[1] + 1 << " " << g.cells[0] + 1
      << "\"/>\n"
      << "        <Geometry GeometryType=\"ORIGIN_DXDY\">\n"
      << "          <DataItem Dimensions=\"2\" Format=\"XML\">" << origin[1] << " " << origin[0] << "</DataItem>\n"
      << "          <DataItem Dimensions=\"2\" Format=\"XML\">" << dx[1] << " " << dx[0] << "</DataItem>\n";
  }
  x << "        </Geometry>\n";
  const std::string cell_dims = three ? std::to_string(g.cells[2]) + " " + std::to_string(g.cells[1]) + " " +
                                            std::to_string(g.cells[0])
                                      : std::to_string(g.cells[1]) + " " + std::to_string(g.cells[0]);
  for (const auto& name : s.names) {
    x << "        <Attribute Name=\"" << name << "\" AttributeType=\"Scalar\" Center=\"Cell\">\n"
      << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << cell_dims << "\" Type=\"HyperSlab\">\n"
      << "            <DataItem Dimensions=\"3 4\" Format=\"XML\">" << b << " 0 0 0 1 1 1 1 1 " << g.cells[2] << " "
      << g.cells[1] << " " << g.cells[0] << "</DataItem>\n"
      << "            <DataItem Dimensions=\"" << nb << " " << g.cells[2] << " " << g.cells[1] << " " << g.cells[0]
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":/fields/" << name << "</DataItem>\n"
      << "          </DataItem>\n"
      << "        </Attribute>\n";
  }
  x << "      </Grid>\n";
  return x.str();
}

}  // namespace

void XdmfIndex::add(const std::string& h5_name, const Snapshot& snap) {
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
