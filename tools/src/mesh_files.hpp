#pragma once
// Meshes as files Blender, MeshLab and ParaView open: binary little-endian PLY and Wavefront OBJ, in the
// local frame, with a sidecar PATH.georef.json that places the local frame in the scenario CRS.
#include <array>
#include <filesystem>
#include <string>

#include "inundate/geometry/surface_mesh.hpp"

namespace inundate::tools {

// Writes PATH.ply and PATH.obj (PATH without extension) and PATH.georef.json {crs_wkt, origin, frame};
// throws std::runtime_error naming the file.
void write_mesh_files(const std::filesystem::path& stem, const geometry::SurfaceMesh& mesh, const std::string& crs_wkt,
                      const std::array<double, 2>& origin);

}  // namespace inundate::tools
