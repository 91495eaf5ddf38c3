// Internal to core/pointcloud: what tinygltf is allowed to read, checked before and while it
// reads. No tinygltf types here (load_gltf.cpp installs the callbacks).
//
// - JSON nested deeper than kMaxJsonDepth is refused before parsing: nlohmann's json values
//   are destroyed recursively, so "[[[[..." of 100 KB overflows the stack.
// - External buffers and images may only be regular files inside the glTF file's folder, of
//   at most kMaxExternalBytes: a uri may otherwise name /dev/zero (endless), a FIFO (blocks),
//   or any readable file via "../" or an absolute path (tinygltf also searches ".").
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace pss::detail {

inline constexpr std::size_t kMaxJsonDepth = 256;
inline constexpr std::size_t kMaxExternalBytes = std::size_t(1) << 31;

// Throws PointCloudError naming `path` when its JSON (a .gltf file, or a .glb's JSON chunk)
// nests deeper than kMaxJsonDepth, or the .glb's chunk header points outside the file.
void check_gltf_nesting(const std::string& path, bool binary);

// The confinement of external files: `folder` is the glTF file's folder (as tinygltf joins it).
struct GltfFolder {
  std::string folder;
};
bool gltf_file_allowed(const std::string& candidate, const GltfFolder& folder);
bool gltf_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& candidate,
                    const GltfFolder& folder);

}  // namespace pss::detail
