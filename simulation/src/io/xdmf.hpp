#pragma once
// Internal: XDMF 3 text that lets ParaView (XDMF3 reader) open the particle datasets of an HDF5 file.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace inundate::sim::io::detail {

// One point-centred attribute of a grid.
struct XdmfAttribute {
  std::string name;          // shown in ParaView
  std::string dataset;       // HDF5 path inside the file, e.g. "/snapshots/000003/velocity"
  bool vector = false;       // N x 3 (Vector) or N (Scalar)
  std::string number_type;   // "Float", "Int", "UInt", "UChar"
  int precision = 8;         // bytes
};

// One Uniform grid of N particles: Polyvertex topology, XYZ geometry from `position`.
struct XdmfGrid {
  std::string name;
  bool has_time = false;
  double time = 0.0;
  std::size_t count = 0;
  std::string position;  // HDF5 path of the N x 3 float64 positions
  std::vector<XdmfAttribute> attributes;
};

// A whole document. `h5_name` is the HDF5 file name relative to the XDMF file (same directory).
// With `temporal`, the grids form a Temporal Collection (each should have a time); otherwise a
// single grid is written on its own.
std::string xdmf_document(std::string_view h5_name, const std::vector<XdmfGrid>& grids, bool temporal);

// Shortest decimal text that reads back to exactly `value`.
std::string exact_decimal(double value);

}  // namespace inundate::sim::io::detail
