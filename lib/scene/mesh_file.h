// Mesh resources of world files: where a `resource` URI points, and reading the file (STL,
// OBJ, COLLADA, PLY and the other formats assimp reads) into a TriangleMesh.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "core/geometry.h"
#include "core/mesh.h"

namespace pgb {

/// The file a mesh resource names: `package://pkg/rest` is `rest` under the first directory
/// of `package_path` (then of the colon-separated ROS_PACKAGE_PATH) that holds a directory
/// `pkg`, or that is itself named `pkg`; `file:///abs` is `/abs`; a plain path is relative to
/// `base_dir`. Returns "" with *why set when no file is found.
std::string resolveMeshResource(const std::string& uri, const std::string& base_dir,
                                const std::vector<std::string>& package_path, std::string* why);

/// Every triangle of the file's meshes, each at its node's transform below the root (the
/// root's own transform left out, as MoveIt does: a COLLADA file's unit and up axis are not
/// applied), scaled by `scale`, with
/// identical vertices joined. The file is read whole (readInputFile: its size bounded, an
/// InputError naming it otherwise) and given to assimp with its extension as the format's hint;
/// *hash (when given) is set to stableHash of its bytes. Throws InvalidMesh with assimp's
/// message, or for a file with no triangles.
std::shared_ptr<const TriangleMesh> readMeshFile(const std::string& path, const Vec3& scale,
                                                 std::uint64_t* hash = nullptr);

/// readMeshFile's reading of the bytes of a file at `path` (its extension the format's hint, its
/// name in assimp's messages).
std::shared_ptr<const TriangleMesh> readMeshBytes(const std::string& bytes, const std::string& path,
                                                  const Vec3& scale);

}  // namespace pgb
