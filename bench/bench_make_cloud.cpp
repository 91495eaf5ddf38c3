// Point clouds of any size for bench/scale.sh, written as binary little-endian PLY with float
// x y z nx ny nz:
//
//   bench_make_cloud bunny N out.ply [mesh.ply]   N points spread by area over the bunny mesh
//                                                 (bench/data/bunny_mesh.ply), normals
//                                                 interpolated from the vertex normals
//   bench_make_cloud wavy N out.ply               N points on a sphere of radius 1 with bumps
//                                                 (r = 1 + 0.04 sin 7x sin 7y sin 7z), exact normals
//
// Deterministic: the same arguments write the same file.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/math.h"

namespace {

using pss::Vec3;

struct Mesh {
  std::vector<Vec3> vertices, normals;
  std::vector<std::array<uint32_t, 3>> faces;
};

// The bunny mesh's own layout: vertex float x y z, face list uchar int. Anything else is refused.
Mesh read_mesh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open " + path);
  std::string line;
  size_t nv = 0, nf = 0;
  while (std::getline(in, line) && line != "end_header") {
    if (std::sscanf(line.c_str(), "element vertex %zu", &nv) == 1) continue;
    std::sscanf(line.c_str(), "element face %zu", &nf);
  }
  Mesh m;
  m.vertices.resize(nv);
  for (Vec3& v : m.vertices) {
    float f[3];
    in.read(reinterpret_cast<char*>(f), sizeof f);
    v = Vec3(f[0], f[1], f[2]);
  }
  for (size_t i = 0; i < nf; ++i) {
    unsigned char n = 0;
    in.read(reinterpret_cast<char*>(&n), 1);
    std::vector<int32_t> idx(n);
    in.read(reinterpret_cast<char*>(idx.data()), std::streamsize(n * sizeof(int32_t)));
    for (int k = 1; k + 1 < n; ++k)
      m.faces.push_back({uint32_t(idx[0]), uint32_t(idx[size_t(k)]), uint32_t(idx[size_t(k) + 1])});
  }
  if (!in) throw std::runtime_error(path + ": not the bunny mesh layout (vertex float xyz, face uchar int)");
  m.normals.assign(nv, Vec3::Zero());
  for (const auto& f : m.faces) {
    const Vec3 n = (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]);
    for (uint32_t i : f) m.normals[i] += n;  // area-weighted
  }
  for (Vec3& n : m.normals) n.normalize();
  return m;
}

void sample_mesh(const Mesh& m, size_t count, std::vector<Vec3>& p, std::vector<Vec3>& n) {
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& f : m.faces) {
    total += 0.5 * (m.vertices[f[1]] - m.vertices[f[0]]).cross(m.vertices[f[2]] - m.vertices[f[0]]).norm();
    cumulative.push_back(total);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uni(0.0, 1.0);
  for (size_t i = 0; i < count; ++i) {
    const size_t t = size_t(std::lower_bound(cumulative.begin(), cumulative.end(), uni(rng) * total) - cumulative.begin());
    const auto& f = m.faces[std::min(t, m.faces.size() - 1)];
    double a = uni(rng), b = uni(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    const double c = 1 - a - b;
    p.push_back(c * m.vertices[f[0]] + a * m.vertices[f[1]] + b * m.vertices[f[2]]);
    n.push_back((c * m.normals[f[0]] + a * m.normals[f[1]] + b * m.normals[f[2]]).normalized());
  }
}

// A Fibonacci lattice on the unit sphere pushed out to the bumpy radius r(d); the normal is the
// numerical gradient of F(q) = |q| - r(q / |q|), whose zero set is the surface.
void sample_wavy(size_t count, std::vector<Vec3>& p, std::vector<Vec3>& n) {
  const double golden = pss::kPi * (3.0 - std::sqrt(5.0));
  auto radius = [](const Vec3& d) {
    return 1.0 + 0.04 * std::sin(7 * d.x()) * std::sin(7 * d.y()) * std::sin(7 * d.z());
  };
  auto field = [&](const Vec3& q) { return q.norm() - radius(q.normalized()); };
  for (size_t i = 0; i < count; ++i) {
    const double z = 1.0 - 2.0 * (double(i) + 0.5) / double(count);
    const double r = std::sqrt(1.0 - z * z), phi = golden * double(i);
    const Vec3 d(r * std::cos(phi), r * std::sin(phi), z);
    const Vec3 q = radius(d) * d;
    const double e = 1e-6;
    Vec3 g;
    for (int k = 0; k < 3; ++k) {
      Vec3 dq = Vec3::Zero();
      dq[k] = e;
      g[k] = (field(q + dq) - field(q - dq)) / (2 * e);
    }
    p.push_back(q);
    n.push_back(g.normalized());
  }
}

void write_ply(const std::string& path, const std::vector<Vec3>& p, const std::vector<Vec3>& n) {
  std::ofstream out(path, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << p.size()
      << "\nproperty float x\nproperty float y\nproperty float z\n"
         "property float nx\nproperty float ny\nproperty float nz\nend_header\n";
  for (size_t i = 0; i < p.size(); ++i) {
    const float f[6] = {float(p[i].x()), float(p[i].y()), float(p[i].z()),
                        float(n[i].x()), float(n[i].y()), float(n[i].z())};
    out.write(reinterpret_cast<const char*>(f), sizeof f);
  }
  if (!out) throw std::runtime_error("cannot write " + path);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4 || (std::strcmp(argv[1], "bunny") != 0 && std::strcmp(argv[1], "wavy") != 0)) {
    std::fprintf(stderr, "usage: bench_make_cloud bunny|wavy N out.ply [mesh.ply]\n");
    return 2;
  }
  try {
    const size_t count = std::strtoull(argv[2], nullptr, 10);
    std::vector<Vec3> p, n;
    p.reserve(count), n.reserve(count);
    if (std::strcmp(argv[1], "bunny") == 0)
      sample_mesh(read_mesh(argc > 4 ? argv[4] : "bench/data/bunny_mesh.ply"), count, p, n);
    else
      sample_wavy(count, p, n);
    write_ply(argv[3], p, n);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_make_cloud: %s\n", e.what());
    return 1;
  }
  return 0;
}
