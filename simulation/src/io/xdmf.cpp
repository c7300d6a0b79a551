#include "xdmf.hpp"

#include <charconv>
#include <system_error>

namespace inundate::sim::io::detail {

namespace {

std::string escape(std::string_view s) {
  std::string out;
  out.reserve(s.size());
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

void data_item(std::string& out, std::string_view indent, std::size_t rows, bool vector, std::string_view number_type,
               int precision, std::string_view h5_name, std::string_view dataset) {
  out += indent;
  out += "<DataItem Dimensions=\"" + std::to_string(rows) + (vector ? " 3" : "") + "\" NumberType=\"";
  out += number_type;
  out += "\" Precision=\"" + std::to_string(precision) + "\" Format=\"HDF\">";
  out += escape(h5_name);
  out += ':';
  out += escape(dataset);
  out += "</DataItem>\n";
}

void grid(std::string& out, std::string_view indent, std::string_view h5_name, const XdmfGrid& g) {
  const std::string in1 = std::string(indent) + "  ";
  const std::string in2 = in1 + "  ";
  out += std::string(indent) + "<Grid Name=\"" + escape(g.name) + "\" GridType=\"Uniform\">\n";
  if (g.has_time) out += in1 + "<Time Value=\"" + exact_decimal(g.time) + "\"/>\n";
  out += in1 + "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + std::to_string(g.count) +
         "\" NodesPerElement=\"1\"/>\n";
  out += in1 + "<Geometry GeometryType=\"XYZ\">\n";
  data_item(out, in2, g.count, true, "Float", 8, h5_name, g.position);
  out += in1 + "</Geometry>\n";
  for (const XdmfAttribute& a : g.attributes) {
    out += in1 + "<Attribute Name=\"" + escape(a.name) + "\" AttributeType=\"" + (a.vector ? "Vector" : "Scalar") +
           "\" Center=\"Node\">\n";
    data_item(out, in2, g.count, a.vector, a.number_type, a.precision, h5_name, a.dataset);
    out += in1 + "</Attribute>\n";
  }
  out += std::string(indent) + "</Grid>\n";
}

}  // namespace

std::string exact_decimal(double value) {
  char buffer[64];
  const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) return "0";
  return std::string(buffer, end);
}

std::string xdmf_document(std::string_view h5_name, const std::vector<XdmfGrid>& grids, bool temporal) {
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n";
  out += "<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n";
  out += "<Xdmf xmlns:xi=\"http://www.w3.org/2001/XInclude\" Version=\"3.0\">\n";
  out += "  <Domain>\n";
  if (temporal) {
    out += "    <Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const XdmfGrid& g : grids) grid(out, "      ", h5_name, g);
    out += "    </Grid>\n";
  } else {
    for (const XdmfGrid& g : grids) grid(out, "    ", h5_name, g);
  }
  out += "  </Domain>\n";
  out += "</Xdmf>\n";
  return out;
}

}  // namespace inundate::sim::io::detail
