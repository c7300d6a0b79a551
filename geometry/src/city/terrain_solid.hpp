#pragma once
// The ground as a closed solid: the height grid's surface on top, vertical sides at the grid's edge and a
// flat bottom, so that OpenVDB can voxelise it like any other closed mesh.
#include "../gis/city_data.hpp"

namespace inundate::geometry {

// Throws CityDataError if the grid is smaller than 2 × 2 or holds NaN. `bottom_z` must lie below the grid.
TriangleMesh terrain_solid(const HeightGrid& grid, double bottom_z);

}  // namespace inundate::geometry
