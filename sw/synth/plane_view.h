// Exact-geometry image pairs for orientation tests: a textured plane seen
// fronto-parallel by a square-pixel camera, and the same view turned in the
// image plane about a given point (what a camera rolling about the ray through
// that point sees). The content at pixel q of the reference view appears in
// the rotated view at
//   c + R(angle) (q - c),   R(a) = [cos a, -sin a; sin a, cos a]
// in image axes (x right, y down), the sense in which the extractor's
// orientation bins count (feature/orientation.h): a feature's bin moves by
// +angle / 11.25 degrees.
#pragma once

#include <cstdint>

#include "common/image.h"

namespace eslam::synth {

struct PlaneViewOptions {
  int width = 640, height = 480;
  double focal_px = 517.3;  // square pixels
  double distance_m = 1.2;  // camera to plane: 2.3 mm per pixel, below the 3 mm texel (no aliasing)
  uint64_t seed = 1;        // of the plane's texture
  int supersampling = 3;    // n x n rays per pixel (intensity)
};

struct PlaneViewPair {
  GreyImage reference;
  GreyImage rotated;
};

// Both views sample one texture (texture.h: texel 3 mm, shapes 1.5-12 cm, seeded) large enough
// for any rotation about a centre inside the image; the reference view depends
// only on the options, never on the centre or angle. The rotated view's sample
// pattern turns with it. Throws std::runtime_error for a bad size, focal
// length, distance or supersampling (1..8).
PlaneViewPair render_rotated_plane(const PlaneViewOptions& options, double centre_x,
                                   double centre_y, double angle_deg);

}  // namespace eslam::synth
