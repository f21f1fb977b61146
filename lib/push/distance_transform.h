// Exact Euclidean distance transform on a 2-D grid (Felzenszwalb & Huttenlocher 2012).
#pragma once

#include <cstdint>
#include <vector>

namespace pgb {

/// For a row-major nx x ny mask, the squared distance in cells from every cell centre to
/// the nearest cell with mask != 0; a huge value (1e20) when the mask is empty.
std::vector<double> squaredDistanceTransform(const std::vector<std::uint8_t>& mask, int nx, int ny);

}  // namespace pgb
