#include "pr2_sim_bullet/scene.h"

#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <functional>

namespace pr2_sim_bullet {

std::shared_ptr<const TriangleMesh> loadMeshFile(const std::string& path, const Eigen::Vector3d& scale,
                                                 const std::string& where) {
  Assimp::Importer importer;
  const aiScene* scene =
      importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType);
  if (!scene || !scene->mRootNode) {
    throw SceneError(where + ": cannot read mesh '" + path + "': " + importer.GetErrorString());
  }
  auto mesh = std::make_shared<TriangleMesh>();
  // Walk the node tree so that each mesh lands where the file places it.
  std::function<void(const aiNode*, const aiMatrix4x4&)> visit = [&](const aiNode* node, const aiMatrix4x4& parent) {
    const aiMatrix4x4 at = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      const aiMesh* am = scene->mMeshes[node->mMeshes[m]];
      const uint32_t base = static_cast<uint32_t>(mesh->vertices.size());
      for (unsigned v = 0; v < am->mNumVertices; ++v) {
        const aiVector3D p = at * am->mVertices[v];
        mesh->vertices.emplace_back(static_cast<float>(p.x * scale.x()), static_cast<float>(p.y * scale.y()),
                                    static_cast<float>(p.z * scale.z()));
      }
      for (unsigned f = 0; f < am->mNumFaces; ++f) {
        const aiFace& face = am->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines carry no surface
        for (int k = 0; k < 3; ++k) mesh->indices.push_back(base + face.mIndices[k]);
      }
    }
    for (unsigned c = 0; c < node->mNumChildren; ++c) visit(node->mChildren[c], at);
  };
  visit(scene->mRootNode, aiMatrix4x4());
  if (mesh->indices.empty()) throw SceneError(where + ": mesh '" + path + "' holds no triangles");
  for (const Eigen::Vector3f& v : mesh->vertices) {
    if (!v.allFinite()) throw SceneError(where + ": mesh '" + path + "' has non-finite vertices");
  }
  return mesh;
}

}  // namespace pr2_sim_bullet
