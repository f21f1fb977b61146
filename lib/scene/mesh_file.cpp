#include "scene/mesh_file.h"

#include <assimp/MemoryIOWrapper.h>
#include <assimp/config.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "core/input_file.h"
#include "core/rng.h"

namespace pgb {

namespace fs = std::filesystem;

std::string resolveMeshResource(const std::string& uri, const std::string& base_dir,
                                const std::vector<std::string>& package_path, std::string* why) {
  std::error_code ec;
  const auto found = [&](const fs::path& p) { return fs::is_regular_file(p, ec); };
  const std::string package = "package://", file = "file://";
  if (uri.rfind(package, 0) == 0) {
    const std::string rest = uri.substr(package.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos || slash == 0 || slash + 1 == rest.size()) {
      *why = "a package URI is package://<package>/<path>";
      return "";
    }
    const std::string pkg = rest.substr(0, slash), rel = rest.substr(slash + 1);
    std::vector<std::string> dirs = package_path;
    if (const char* env = std::getenv("ROS_PACKAGE_PATH")) {
      std::stringstream ss(env);
      std::string d;
      while (std::getline(ss, d, ':'))
        if (!d.empty()) dirs.push_back(d);
    }
    for (const std::string& d : dirs) {
      const fs::path root(d);
      if (fs::is_directory(root / pkg, ec) && found(root / pkg / rel))
        return (root / pkg / rel).lexically_normal().string();
      if (root.filename() == pkg && found(root / rel))
        return (root / rel).lexically_normal().string();
    }
    std::string searched;
    for (const std::string& d : dirs) searched += (searched.empty() ? "" : ", ") + d;
    *why = "no package \"" + pkg + "\" holding " + rel + " on world.package_path or " +
           "ROS_PACKAGE_PATH (searched: " + (searched.empty() ? "nothing" : searched) + ")";
    return "";
  }
  fs::path p = uri.rfind(file, 0) == 0 ? fs::path(uri.substr(file.size())) : fs::path(uri);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  if (found(p)) return p.lexically_normal().string();
  *why = (fs::exists(p, ec) ? "not a regular file: " : "no such file: ") +
         p.lexically_normal().string();
  return "";
}

namespace {

// Nodes deeper than this below the root: a malformed file, not a scene graph.
constexpr int kMaxNodeDepth = 256;

void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, int depth,
             const Vec3& scale, std::vector<Eigen::Vector3d>& vertices,
             std::vector<std::array<int, 3>>& triangles) {
  if (depth > kMaxNodeDepth) {
    throw InvalidMesh("its node tree is deeper than " + std::to_string(kMaxNodeDepth));
  }
  const bool root = depth == 0;
  const aiMatrix4x4 T = root ? parent : parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    const int base = static_cast<int>(vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D p = T * mesh->mVertices[v];
      vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;  // points and lines (aiProcess_SortByPType)
      triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                           base + static_cast<int>(face.mIndices[1]),
                           base + static_cast<int>(face.mIndices[2])});
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    collect(scene, node->mChildren[c], T, depth + 1, scale, vertices, triangles);
}

}  // namespace

std::shared_ptr<const TriangleMesh> readMeshFile(const std::string& path, const Vec3& scale,
                                                 std::uint64_t* hash) {
  const std::string bytes = readInputFile(path);  // size-bounded, as every input file
  if (hash) *hash = stableHash(bytes);
  return readMeshBytes(bytes, path, scale);
}

std::shared_ptr<const TriangleMesh> readMeshBytes(const std::string& bytes, const std::string& path,
                                                  const Vec3& scale) {
  Assimp::Importer importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
  // Only positions matter: without the other components, JoinIdenticalVertices joins the
  // corners an STL repeats per face (each with its face's normal), so a closed mesh is one.
  importer.SetPropertyInteger(
      AI_CONFIG_PP_RVC_FLAGS,
      aiComponent_NORMALS | aiComponent_TANGENTS_AND_BITANGENTS | aiComponent_COLORS |
          aiComponent_TEXCOORDS | aiComponent_BONEWEIGHTS | aiComponent_ANIMATIONS |
          aiComponent_TEXTURES | aiComponent_LIGHTS | aiComponent_CAMERAS | aiComponent_MATERIALS);
  const std::string ext = fs::path(path).extension().string();
  const aiScene* scene = importer.ReadFileFromMemory(
      bytes.data(), bytes.size(),
      aiProcess_RemoveComponent | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
          aiProcess_SortByPType | aiProcess_FindDegenerates,
      ext.empty() ? "" : ext.c_str() + 1);
  if (scene == nullptr || scene->mRootNode == nullptr) {
    // Read from memory, assimp names the file by a placeholder: the file's own name instead.
    std::string why = importer.GetErrorString();
    const std::string placeholder = std::string(AI_MEMORYIO_MAGIC_FILENAME) + ext;
    for (std::size_t at; (at = why.find(placeholder)) != std::string::npos;) {
      why.replace(at, placeholder.size(), fs::path(path).filename().string());
    }
    throw InvalidMesh("assimp could not read it: " + why);
  }
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  collect(scene, scene->mRootNode, aiMatrix4x4(), 0, scale, vertices, triangles);
  if (triangles.empty()) throw InvalidMesh("the file holds no triangles");
  // Degenerate faces assimp keeps as triangles with a repeated index go.
  std::vector<std::array<int, 3>> kept;
  kept.reserve(triangles.size());
  for (const auto& t : triangles)
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) kept.push_back(t);
  if (kept.empty()) throw InvalidMesh("the file holds no triangles of three distinct vertices");
  return TriangleMesh::make(std::move(vertices), std::move(kept));
}

}  // namespace pgb
