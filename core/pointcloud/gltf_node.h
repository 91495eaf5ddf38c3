// A glTF node's local transform (its matrix, or translation * rotation * scale), shared by
// the point-cloud loader and the mesh loader. Needs <tiny_gltf.h> included first.
#pragma once

#include "core/math.h"

namespace pss::detail {

inline Mat4 gltf_node_matrix(const tinygltf::Node& node) {
  Mat4 m = Mat4::Identity();
  if (node.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) m(r, c) = node.matrix[std::size_t(c * 4 + r)];  // column-major
    return m;
  }
  Mat3 linear = Mat3::Identity();
  if (node.rotation.size() == 4)  // glTF stores x, y, z, w; Eigen's constructor takes w first
    linear = Eigen::Quaterniond(node.rotation[3], node.rotation[0], node.rotation[1], node.rotation[2])
                 .normalized()
                 .toRotationMatrix();
  if (node.scale.size() == 3) linear = linear * Vec3(node.scale[0], node.scale[1], node.scale[2]).asDiagonal();
  m.topLeftCorner<3, 3>() = linear;
  if (node.translation.size() == 3) m.topRightCorner<3, 1>() = Vec3(node.translation[0], node.translation[1], node.translation[2]);
  return m;
}

}  // namespace pss::detail
