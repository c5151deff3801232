// Image Smoother (paper Fig. 4): 7x7 Gaussian (sigma 2) with the separable
// integer kernel w = tables::kGaussWeights (sums to 256):
//   S(x, y) = (sum_{i,j=-3..3} w[j+3] w[i+3] I(x+i, y+j) + 2^15) >> 16
// defined for 3 <= x < width - 3, 3 <= y < height - 3 (features never read
// further out). The result is 0..255. Computed as the RTL does it, a vertical
// pass then a horizontal pass at full precision, which equals the 2-D sum.
#pragma once

#include <cstdint>
#include <vector>

#include "common/image.h"
#include "feature/fast.h"  // Pixel

namespace eslam {

uint8_t smooth_pixel(const GreyImage& img, int x, int y);

// The whole level; pixels closer than 3 to an edge are 0.
GreyImage smooth_image(const GreyImage& img);

// S only where it is needed: at every pixel within `radius` in x and in y of
// one of `points` (and, per row, between the first and last such pixel; where
// S is defined), 0 elsewhere. Equal to smooth_image at all those pixels.
GreyImage smooth_image_near(const GreyImage& img, const std::vector<Pixel>& points, int radius);

}  // namespace eslam
