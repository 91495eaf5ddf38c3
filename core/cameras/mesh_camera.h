// mesh_camera { rays_per_pixel distribution [max_distance] mesh { } ... [smooth] }: every
// camera ray starts on a face of a mesh and leaves along the face's normal (POV-Ray 3.7's
// experimental mesh camera). Unlike the projections of registry.h it maps whole pixels, not
// image-plane offsets, to rays, and a pixel may take several rays (one per mesh).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/ray.h"
#include "core/shapes/mesh/mesh_data.h"
#include "core/transform.h"

namespace pss {

struct Camera;

class MeshCamera {
 public:
  // How pixels find their faces (POV-Ray's distribution types 0-3).
  enum class Distribution {
    PerRay,     // 0: ray k of pixel i: face i of mesh k
    Summed,     // 1: the meshes' faces as one list; pixel i: face i
    SideBySide, // 2: the image split into one column of pixels per mesh (stereo pairs)
    UvMap,      // 3: the face whose uv triangle holds the pixel's (u, v) = its image position
  };
  struct Mesh {
    std::shared_ptr<const MeshData> data;
    Transform to_world;
  };
  // The most rays a pixel may take (so an absurd count is refused, not looped over).
  static constexpr int kMaxRaysPerPixel = 4096;

  // The meshes are checked by the caller (parser): at least one, none empty, and for UvMap the
  // first has uv coordinates on every face.
  MeshCamera(int rays_per_pixel, Distribution distribution, double max_distance, bool smooth,
             std::vector<Mesh> meshes);

  int rays_per_pixel() const { return rays_per_pixel_; }
  Distribution distribution() const { return distribution_; }
  // The longest a camera ray may reach (infinite when none was given).
  double max_distance() const { return max_distance_; }
  bool smooth() const { return smooth_; }
  const std::vector<Mesh>& meshes() const { return meshes_; }

  // Ray `ray_number` of the sample at image position (px, py) (pixels, the pixel's centre at
  // +0.5) of a width x height image; false where that ray has no face (POV-Ray shoots none).
  // Pixel row j > 0 takes face row j - 1, as POV-Ray 3.7.0 (see make_ray).
  // The camera's location.z moves the start along the face normal, a direction.z below
  // zero reverses it (POV-Ray's rules). Unit direction.
  bool make_ray(const Camera& c, double px, double py, int width, int height, int ray_number, Ray& out) const;

 private:
  struct Face {
    Vec3 centroid;  // from the vertices in single precision, as POV-Ray keeps a mesh
    Vec3 normal;    // unit, (p3 - p1) x (p2 - p1) as POV-Ray orients a mesh triangle
  };
  // Faces of the UvMap mesh by uv cell: each cell lists, in face order, the faces whose uv
  // bounds touch it, so a lookup finds the first face holding a point, as POV-Ray does.
  struct UvGrid {
    int cells = 1;
    std::vector<std::uint32_t> start;  // cells*cells + 1 offsets into faces
    std::vector<std::uint32_t> faces;
  };

  bool face_ray(const Camera& c, int mesh, std::size_t face, Ray& out) const;
  bool uv_ray(const Camera& c, double u, double v, Ray& out) const;
  void finish_ray(const Camera& c, const Mesh& m, Vec3 origin, Vec3 normal, Ray& out) const;
  void build_uv_grid();

  int rays_per_pixel_;
  Distribution distribution_;
  double max_distance_;
  bool smooth_;
  std::vector<Mesh> meshes_;
  std::vector<std::vector<Face>> faces_;  // per mesh
  std::vector<std::size_t> face_offsets_;  // Summed: faces before mesh k
  UvGrid uv_grid_;
};

}  // namespace pss
