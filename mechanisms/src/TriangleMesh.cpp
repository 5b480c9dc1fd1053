#include "singularis/mechanisms/TriangleMesh.h"

#include <stdexcept>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

namespace singularis::mechanisms
{
    TriangleMesh loadTriangleMesh(const std::string &path, const Eigen::Vector3d &scale)
    {
        Assimp::Importer importer;
        importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
        const aiScene *scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                                           aiProcess_PreTransformVertices | aiProcess_SortByPType);
        if (!scene)
            throw std::runtime_error(importer.GetErrorString());
        TriangleMesh mesh;
        for (unsigned m = 0; m < scene->mNumMeshes; ++m)
        {
            const aiMesh &part = *scene->mMeshes[m];
            const int offset = static_cast<int>(mesh.vertices.size());
            for (unsigned v = 0; v < part.mNumVertices; ++v)
                mesh.vertices.emplace_back(Eigen::Vector3d(part.mVertices[v].x, part.mVertices[v].y, part.mVertices[v].z)
                                               .cwiseProduct(scale));
            for (unsigned f = 0; f < part.mNumFaces; ++f)
            {
                const aiFace &face = part.mFaces[f];
                if (face.mNumIndices == 3)
                    mesh.triangles.emplace_back(offset + static_cast<int>(face.mIndices[0]),
                                                offset + static_cast<int>(face.mIndices[1]),
                                                offset + static_cast<int>(face.mIndices[2]));
            }
        }
        if (mesh.triangles.empty())
            throw std::runtime_error("no triangle in the file");
        return mesh;
    }
}
