// The synthetic indoor scene: a closed room (axis-aligned, z up, floor at
// z = 0) and a few axis-aligned boxes standing on its floor, every face with
// its own procedural texture (texture.h), and exact ray casting against them.
// World frame: the room's corner (0, 0, 0); x along its length, y across, z up.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "synth/texture.h"

namespace eslam::synth {

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Ones();
};

struct SceneOptions {
  Eigen::Vector3d room_size{6.0, 5.0, 3.0};  // m
  int min_boxes = 3, max_boxes = 6;          // count drawn from the seed
  TextureStyle texture;
};

// Where the camera may go: it stays within `camera_extent` of `camera_centre`
// (trajectory.h), which keeps it inside the room and outside every box (0.85 m
// or more from them in the default 6 m room), looking along `heading_rad`
// (about z, 0 = +x) at the boxes.
struct Scene {
  Box room;
  std::vector<Box> boxes;
  // Surface s: the room's faces are 0..5, box b's faces 6 + 6 b .. 6 + 6 b + 5.
  // Face f of a box is on axis f / 2, at its min (f even) or max (f odd) side;
  // its texture coordinates (u, v) are the offsets from the box's min corner
  // along axes (f/2 + 1) % 3 and (f/2 + 2) % 3.
  std::vector<Texture> textures;
  Eigen::Vector3d camera_centre = Eigen::Vector3d::Zero();
  Eigen::Vector3d camera_extent = Eigen::Vector3d::Zero();
  double heading_rad = 0;
  Eigen::Vector3d light_dir{0.3, 0.5, 0.81};  // unit, towards the light
};

// The room of options.room_size with min_boxes..max_boxes seeded boxes
// (0.3-0.9 m footprint, 0.3-1.3 m high, not touching) in its far part
// (x > 0.7 room length), the camera region in the middle. Deterministic for a
// seed. Throws std::runtime_error for a room smaller than 4 x 3 x 2.2 m or a
// box count range outside 0..20.
Scene make_room_scene(uint64_t seed, const SceneOptions& options = {});

struct Hit {
  double t = 0;  // ray parameter: point = origin + t * direction
  int surface = -1;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // unit, towards the ray's origin
  double u = 0, v = 0;                               // texture coordinates, m
};

// The first surface hit by origin + t * direction, t > 0 (direction need not
// be unit). The origin must be inside the room, outside every box; then every
// ray hits something and this returns true (false only for a zero direction
// or an origin outside the room). Only the boxes b with bit b of box_mask set
// are tested (a renderer's culling: leave the default unless the others
// cannot be hit).
bool cast_ray(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              Hit* hit, uint32_t box_mask = 0xFFFFFFFFu);

// The 8 corners of a box, bit i of the index choosing max (1) or min (0) on axis i.
Eigen::Vector3d box_corner(const Box& box, int index);

}  // namespace eslam::synth
