#include "synth/scene.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "synth/random.h"

namespace eslam::synth {
namespace {

bool overlaps(const Box& a, const Box& b, double gap) {
  for (int i = 0; i < 2; ++i)
    if (a.max[i] + gap <= b.min[i] || b.max[i] + gap <= a.min[i]) return false;
  return true;
}

void add_face_textures(const Box& box, uint64_t seed, int first_surface, const TextureStyle& style,
                       std::vector<Texture>* textures) {
  const Eigen::Vector3d size = box.max - box.min;
  for (int f = 0; f < 6; ++f) {
    const int axis = f / 2;
    textures->emplace_back(size[(axis + 1) % 3], size[(axis + 2) % 3],
                           derive_seed(seed, static_cast<uint64_t>(first_surface + f)), style);
  }
}

// Fills the hit of face `face` (axis face / 2) of `box` at parameter t.
void fill_hit(const Box& box, int face, int surface, double t, const Eigen::Vector3d& origin,
              const Eigen::Vector3d& direction, bool inside, Hit* hit) {
  const int axis = face / 2;
  hit->t = t;
  hit->surface = surface;
  hit->point = origin + t * direction;
  hit->normal = Eigen::Vector3d::Zero();
  const double outward = (face % 2 == 1) ? 1.0 : -1.0;
  hit->normal[axis] = inside ? -outward : outward;
  hit->u = hit->point[(axis + 1) % 3] - box.min[(axis + 1) % 3];
  hit->v = hit->point[(axis + 2) % 3] - box.min[(axis + 2) % 3];
}

}  // namespace

Scene make_room_scene(uint64_t seed, const SceneOptions& options) {
  const Eigen::Vector3d& size = options.room_size;
  if (!(size.x() >= 4 && size.y() >= 3 && size.z() >= 2.2))
    throw std::runtime_error("synth scene: room size must be at least 4 x 3 x 2.2 m");
  if (options.min_boxes < 0 || options.max_boxes < options.min_boxes || options.max_boxes > 20)
    throw std::runtime_error("synth scene: box count range " + std::to_string(options.min_boxes) +
                             ".." + std::to_string(options.max_boxes) +
                             " must satisfy 0 <= min <= max <= 20");
  Scene scene;
  scene.room.min = Eigen::Vector3d::Zero();
  scene.room.max = size;
  scene.camera_centre = Eigen::Vector3d(0.5 * size.x(), 0.5 * size.y(), 1.35);
  scene.camera_extent = Eigen::Vector3d(0.35, 0.5, 0.12);
  scene.heading_rad = 0;
  scene.light_dir.normalize();

  SplitMix64 rng(derive_seed(seed, 1000));
  const int count = rng.integer(options.min_boxes, options.max_boxes);
  const double x_lo = 0.7 * size.x();
  for (int tries = 0; static_cast<int>(scene.boxes.size()) < count && tries < 1000; ++tries) {
    Box b;
    const double w = rng.uniform(0.3, 0.9), d = rng.uniform(0.3, 0.9), h = rng.uniform(0.3, 1.3);
    b.min = Eigen::Vector3d(rng.uniform(x_lo, size.x() - 0.1 - w),
                            rng.uniform(0.2, size.y() - 0.2 - d), 0);
    b.max = b.min + Eigen::Vector3d(w, d, h);
    bool free = true;
    for (const Box& other : scene.boxes) free = free && !overlaps(b, other, 0.1);
    if (free) scene.boxes.push_back(b);
  }

  add_face_textures(scene.room, seed, 0, options.texture, &scene.textures);
  for (size_t b = 0; b < scene.boxes.size(); ++b)
    add_face_textures(scene.boxes[b], seed, 6 + 6 * static_cast<int>(b), options.texture,
                      &scene.textures);
  return scene;
}

bool cast_ray(const Scene& scene, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              Hit* hit, uint32_t box_mask) {
  const double o[3] = {origin.x(), origin.y(), origin.z()};
  const double d[3] = {direction.x(), direction.y(), direction.z()};
  double inv[3];
  for (int a = 0; a < 3; ++a) inv[a] = d[a] != 0 ? 1.0 / d[a] : 0.0;
  // The room from inside: the nearest exit face.
  double t_best = std::numeric_limits<double>::infinity();
  int face_best = -1;
  for (int a = 0; a < 3; ++a) {
    if (o[a] < scene.room.min[a] || o[a] > scene.room.max[a]) return false;
    if (d[a] == 0) continue;
    const bool up = d[a] > 0;
    const double t = ((up ? scene.room.max[a] : scene.room.min[a]) - o[a]) * inv[a];
    if (t < t_best) {
      t_best = t;
      face_best = 2 * a + (up ? 1 : 0);
    }
  }
  if (face_best < 0) return false;
  const Box* box_best = &scene.room;
  int surface_best = face_best;
  bool inside = true;
  // Boxes from outside: slab test, the entry face.
  for (size_t b = 0; b < scene.boxes.size(); ++b) {
    if (((box_mask >> b) & 1u) == 0) continue;
    const Box& box = scene.boxes[b];
    double t_near = -std::numeric_limits<double>::infinity(), t_far = t_best;
    int face_near = -1;
    bool miss = false;
    for (int a = 0; a < 3 && !miss; ++a) {
      if (d[a] == 0) {
        miss = o[a] < box.min[a] || o[a] > box.max[a];
        continue;
      }
      double t0 = (box.min[a] - o[a]) * inv[a], t1 = (box.max[a] - o[a]) * inv[a];
      int f0 = 2 * a;
      if (t0 > t1) {
        std::swap(t0, t1);
        f0 = 2 * a + 1;
      }
      if (t0 > t_near) {
        t_near = t0;
        face_near = f0;
      }
      if (t1 < t_far) t_far = t1;
      miss = t_near > t_far;
    }
    if (!miss && face_near >= 0 && t_near > 0 && t_near < t_best) {
      t_best = t_near;
      face_best = face_near;
      box_best = &box;
      surface_best = 6 + 6 * static_cast<int>(b) + face_near;
      inside = false;
    }
  }
  fill_hit(*box_best, face_best, surface_best, t_best, origin, direction, inside, hit);
  return true;
}

Eigen::Vector3d box_corner(const Box& box, int index) {
  Eigen::Vector3d p;
  for (int a = 0; a < 3; ++a) p[a] = ((index >> a) & 1) ? box.max[a] : box.min[a];
  return p;
}

}  // namespace eslam::synth
