#pragma once
// preview.png: a picture of the particle kinds — the top view in 3D (the kind of the highest particle of
// each column), the side view in 2D. Fluid blue, solids grey (3D: lighter the higher their top), body red,
// empty white.
#include <filesystem>

#include "inundate/simulation/particles.hpp"

namespace inundate::tools {

// At most `max_pixels` along the longer side. Throws std::runtime_error naming the file (GDAL's PNG driver).
void write_kind_preview(const sim::Particles& particles, double dx, const std::filesystem::path& path,
                        int max_pixels = 1600);

}  // namespace inundate::tools
