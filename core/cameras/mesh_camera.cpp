#include "core/cameras/mesh_camera.h"

#include <algorithm>
#include <cmath>

#include "core/camera.h"

namespace pss {

namespace {

// POV-Ray's EPSILON: a direction.z below -EPSILON reverses the rays.
constexpr double kReverseEpsilon = 1e-10;

Vec3 to_float(const Vec3& v) { return v.cast<float>().cast<double>(); }

// (p3 - p1) x (p2 - p1), unit, in single precision; zero for a degenerate triangle (POV-Ray
// leaves those out of a mesh, so they take no pixel).
Vec3 face_normal(const Vec3& p1, const Vec3& p2, const Vec3& p3) {
  const Vec3 n = (p3 - p1).cross(p2 - p1);
  const double len = n.norm();
  return len > 0 ? to_float(n / len) : Vec3::Zero();
}

// The uv corners of a face (UvMap meshes have uvs on every face: checked by the parser).
std::array<Eigen::Vector2d, 3> face_uvs(const MeshData& m, const MeshTriangle& t) {
  return {m.uvs[size_t(t.uv[0])], m.uvs[size_t(t.uv[1])], m.uvs[size_t(t.uv[2])]};
}

}  // namespace

MeshCamera::MeshCamera(int rays_per_pixel, Distribution distribution, double max_distance, bool smooth,
                       std::vector<Mesh> meshes)
    : rays_per_pixel_(rays_per_pixel),
      distribution_(distribution),
      max_distance_(max_distance > kReverseEpsilon ? max_distance : kInfinity),
      smooth_(smooth),
      meshes_(std::move(meshes)) {
  std::size_t total = 0;
  for (const Mesh& m : meshes_) {
    std::vector<Face>& faces = faces_.emplace_back();
    for (const MeshTriangle& t : m.data->triangles) {
      const Vec3 &p1 = m.data->vertices[size_t(t.v[0])], &p2 = m.data->vertices[size_t(t.v[1])],
                 &p3 = m.data->vertices[size_t(t.v[2])];
      const Vec3 n = face_normal(p1, p2, p3);
      if (n == Vec3::Zero()) continue;
      // POV-Ray sums the single-precision vertices in single precision, then divides.
      const Eigen::Vector3f sum = p1.cast<float>() + p2.cast<float>() + p3.cast<float>();
      faces.push_back({sum.cast<double>() / 3.0, n});
    }
    face_offsets_.push_back(total);
    total += faces.size();
  }
  face_offsets_.push_back(total);
  if (distribution_ == Distribution::UvMap) build_uv_grid();
}

// UvMap: faces listed per cell of a grid over uv [0, 1]^2 by their uv bounds, in face order.
void MeshCamera::build_uv_grid() {
  const MeshData& m = *meshes_[0].data;
  UvGrid& g = uv_grid_;
  g.cells = std::clamp(int(std::sqrt(double(m.triangles.size()))), 1, 512);
  auto cell = [&](double t) { return std::clamp(int(std::floor(t * g.cells)), 0, g.cells - 1); };
  std::vector<std::vector<std::uint32_t>> lists(size_t(g.cells) * size_t(g.cells));
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto uv = face_uvs(m, m.triangles[f]);
    const Eigen::Vector2d lo = uv[0].cwiseMin(uv[1]).cwiseMin(uv[2]), hi = uv[0].cwiseMax(uv[1]).cwiseMax(uv[2]);
    if (hi.x() < 0 || hi.y() < 0 || lo.x() > 1 || lo.y() > 1) continue;  // no pixel lies there
    for (int j = cell(lo.y()); j <= cell(hi.y()); ++j)
      for (int i = cell(lo.x()); i <= cell(hi.x()); ++i) lists[size_t(j * g.cells + i)].push_back(std::uint32_t(f));
  }
  g.start.assign(1, 0);
  for (const auto& l : lists) {
    g.faces.insert(g.faces.end(), l.begin(), l.end());
    g.start.push_back(std::uint32_t(g.faces.size()));
  }
}

bool MeshCamera::make_ray(const Camera& c, double px, double py, int width, int height, int ray_number,
                          Ray& out) const {
  // POV-Ray 3.7.0 takes the sample half a pixel up from the centre (measured: its rows index
  // one face row back, rows 0 and 1 sharing the first; the last face row takes no pixel), and
  // distribution 3 reads uv at the pixel's corner.
  if (distribution_ == Distribution::UvMap) return uv_ray(c, (px - 0.5) / width, 1.0 - (py - 0.5) / height, out);
  // The other distributions index faces by whole pixels (sub-pixel samples share a face).
  const auto x = std::size_t(std::clamp(std::floor(px), 0.0, width - 1.0));
  const auto y = std::size_t(std::clamp(std::floor(py - 1.0), 0.0, height - 1.0));
  const std::size_t pixel = y * std::size_t(width) + x;
  switch (distribution_) {
    case Distribution::PerRay:
      return face_ray(c, ray_number, pixel, out);
    case Distribution::Summed: {
      // POV-Ray 3.7 offsets ray k by k times the face count (its docs say k times the pixel
      // count), so only the first ray of a pixel ever has a face.
      const std::size_t face = pixel + std::size_t(ray_number) * face_offsets_.back();
      if (face >= face_offsets_.back()) return false;
      const auto mesh = std::upper_bound(face_offsets_.begin(), face_offsets_.end(), face) - face_offsets_.begin() - 1;
      return face_ray(c, int(mesh), face - face_offsets_[size_t(mesh)], out);
    }
    case Distribution::SideBySide: {
      // Mesh k takes the k-th column block; POV-Ray indexes its faces by the block's width
      // but the whole image's x (so the blocks right of the first start one row further on).
      const std::size_t n = meshes_.size();
      const auto mesh = std::min(n - 1, std::size_t(double(x) / (double(width) / double(n))));
      return face_ray(c, int(mesh), y * (std::size_t(width) / n) + x, out);
    }
    case Distribution::UvMap:
      break;
  }
  return false;
}

bool MeshCamera::face_ray(const Camera& c, int mesh, std::size_t face, Ray& out) const {
  const std::vector<Face>& faces = faces_[size_t(mesh)];
  if (face >= faces.size()) return false;
  finish_ray(c, meshes_[size_t(mesh)], faces[face].centroid, faces[face].normal, out);
  return true;
}

// The first face (in mesh order) whose uv triangle holds (u, v), at the point of the same
// barycentric weights; its normal, or with smooth the vertex normals interpolated there.
bool MeshCamera::uv_ray(const Camera& c, double u, double v, Ray& out) const {
  const MeshData& m = *meshes_[0].data;
  const UvGrid& g = uv_grid_;
  const int i = std::clamp(int(std::floor(u * g.cells)), 0, g.cells - 1);
  const int j = std::clamp(int(std::floor(v * g.cells)), 0, g.cells - 1);
  const auto cell = size_t(j * g.cells + i);
  for (std::uint32_t k = g.start[cell]; k < g.start[cell + 1]; ++k) {
    const MeshTriangle& t = m.triangles[g.faces[k]];
    const auto uv = face_uvs(m, t);
    const double scale = (uv[1].x() - uv[0].x()) * (uv[2].y() - uv[0].y()) - (uv[2].x() - uv[0].x()) * (uv[1].y() - uv[0].y());
    if (scale == 0) continue;
    auto weight = [&](int a, int b) {
      return ((uv[size_t(a)].x() - u) * (uv[size_t(b)].y() - v) - (uv[size_t(b)].x() - u) * (uv[size_t(a)].y() - v)) / scale;
    };
    const double b1 = weight(1, 2), b2 = weight(2, 0), b3 = weight(0, 1);
    if (b1 < 0 || b2 < 0 || b3 < 0) continue;
    const Vec3 p = b1 * to_float(m.vertices[size_t(t.v[0])]) + b2 * to_float(m.vertices[size_t(t.v[1])]) +
                   b3 * to_float(m.vertices[size_t(t.v[2])]);
    Vec3 n = face_normal(m.vertices[size_t(t.v[0])], m.vertices[size_t(t.v[1])], m.vertices[size_t(t.v[2])]);
    if (n == Vec3::Zero()) continue;  // POV-Ray has no such face
    if (smooth_ && t.n[0] >= 0) {
      auto vn = [&](int k2) { return to_float(m.normals[size_t(t.n[size_t(k2)])].normalized()); };
      n = b1 * vn(0) + b2 * vn(1) + b3 * vn(2);  // not renormalised: POV-Ray offsets by it as is
    }
    finish_ray(c, meshes_[0], p, n, out);
    return true;
  }
  return false;
}

// location.z moves the start along the normal, direction.z < 0 reverses the ray, then the
// mesh's transform (the normal by its inverse transpose).
void MeshCamera::finish_ray(const Camera& c, const Mesh& m, Vec3 origin, Vec3 normal, Ray& out) const {
  origin += c.location.z() * normal;
  if (c.direction.z() < -kReverseEpsilon) normal = -normal;
  out.origin = m.to_world.point(origin);
  out.dir = m.to_world.normal(normal).normalized();
  out.leaves = nullptr;
}

}  // namespace pss
