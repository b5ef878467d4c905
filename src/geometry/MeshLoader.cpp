#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/config.h>
#include <assimp/Importer.hpp>
#include <filesystem>

#include "ompl_hnt/Error.h"
#include "ompl_hnt/geometry/Bounds.h"
#include "ompl_hnt/geometry/MeshLoader.h"

namespace ompl_hnt
{
    namespace
    {
        void appendNode(const aiScene& scene, const aiNode& node, const aiMatrix4x4& parent,
                        TriangleMesh& out)
        {
            const aiMatrix4x4 transform = parent * node.mTransformation;
            for (unsigned m = 0; m < node.mNumMeshes; ++m)
            {
                const aiMesh& mesh = *scene.mMeshes[node.mMeshes[m]];
                const int base = static_cast<int>(out.vertices.size());
                for (unsigned v = 0; v < mesh.mNumVertices; ++v)
                {
                    const aiVector3D p = transform * mesh.mVertices[v];
                    out.vertices.emplace_back(p.x, p.y, p.z);
                }
                for (unsigned f = 0; f < mesh.mNumFaces; ++f)
                {
                    const aiFace& face = mesh.mFaces[f];
                    if (face.mNumIndices == 3)
                        out.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                                 base + static_cast<int>(face.mIndices[1]),
                                                 base + static_cast<int>(face.mIndices[2])});
                }
            }
            for (unsigned c = 0; c < node.mNumChildren; ++c)
                appendNode(scene, *node.mChildren[c], transform, out);
        }
    }  // namespace

    bool isMeshScale(const Eigen::Vector3d& scale)
    {
        return scale.allFinite() && (scale.array() != 0).all();
    }

    TriangleMesh loadMesh(const std::string& path, const Eigen::Vector3d& scale,
                          const Eigen::Vector3d& position)
    {
        if (!std::filesystem::is_regular_file(path))
            throw FileError(path, "mesh file not found");
        if (!isMeshScale(scale))
            throw FileError(path, "mesh scale must be finite and non-zero on every axis");
        Assimp::Importer importer;
        // A Collada file's coordinates as written, as Gazebo, RViz and MoveIt place them in their link:
        // assimp would turn a Z_UP file to Y-up.
        importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION, true);
        const aiScene* scene =
            importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices);
        if (!scene || !scene->mRootNode)
            throw FileError(path, std::string("cannot read mesh: ") + importer.GetErrorString());
        TriangleMesh mesh;
        appendNode(*scene, *scene->mRootNode, aiMatrix4x4(), mesh);
        if (mesh.triangles.empty())
            throw FileError(path, "mesh has no triangles");
        for (auto& v : mesh.vertices)
            v = v.cwiseProduct(scale) + position;
        for (const auto& v : mesh.vertices)
        {
            if (!v.allFinite())
                throw FileError(path, "mesh has non-finite vertices");
            if (v.cwiseAbs().maxCoeff() > Bounds::kLargestCoordinate)
                throw FileError(path, "mesh vertex (" + formatPoint(v) + ") with scale (" +
                                          formatPoint(scale) + ") " + Bounds::kBeyondTheLargestCoordinate);
        }
        return mesh;
    }
}  // namespace ompl_hnt
