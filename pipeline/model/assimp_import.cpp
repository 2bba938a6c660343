#include "pipeline/model/assimp_import.h"

#include <assimp/GltfMaterial.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cmath>
#include <filesystem>
#include <map>

#include "pipeline/model/texture_image.h"

namespace fvss::pipeline {

namespace {

Result<Vec3f> axis_of(const std::string& spec, const char* what) {
  if (spec.size() != 2 || (spec[0] != '+' && spec[0] != '-') || spec[1] < 'x' || spec[1] > 'z')
    return Error{std::string(what) + " axis '" + spec + "' is not one of +x, -x, +y, -y, +z, -z"};
  Vec3f v{0, 0, 0};
  v[static_cast<std::size_t>(spec[1] - 'x')] = spec[0] == '+' ? 1.f : -1.f;
  return v;
}

// The rotation taking the source's forward to +x and up to +z, as a quaternion (x, y, z, w).
Result<std::array<float, 4>> axes_rotation(const SourceAxes& axes) {
  auto forward = axis_of(axes.forward, "forward");
  if (!forward) return forward.take_error();
  auto up = axis_of(axes.up, "up");
  if (!up) return up.take_error();
  const Vec3f f = *forward, u = *up;
  if (f[0] * u[0] + f[1] * u[1] + f[2] * u[2] != 0) return Error{"forward and up axes must differ in direction"};
  const Vec3f l{u[1] * f[2] - u[2] * f[1], u[2] * f[0] - u[0] * f[2], u[0] * f[1] - u[1] * f[0]};  // up x forward
  // Rows: the model frame's axes expressed in the source frame (a rotation matrix R with
  // model = R * source).
  const double m[3][3] = {{f[0], f[1], f[2]}, {l[0], l[1], l[2]}, {u[0], u[1], u[2]}};
  aiMatrix3x3 r(static_cast<float>(m[0][0]), static_cast<float>(m[0][1]), static_cast<float>(m[0][2]),
                static_cast<float>(m[1][0]), static_cast<float>(m[1][1]), static_cast<float>(m[1][2]),
                static_cast<float>(m[2][0]), static_cast<float>(m[2][1]), static_cast<float>(m[2][2]));
  const aiQuaternion q(r);
  return std::array<float, 4>{q.x, q.y, q.z, q.w};
}

formats::AlphaMode alpha_mode(const aiMaterial& material, float opacity) {
  aiString mode;
  if (material.Get(AI_MATKEY_GLTF_ALPHAMODE, mode) == AI_SUCCESS) {
    if (std::string(mode.C_Str()) == "MASK") return formats::AlphaMode::kMask;
    if (std::string(mode.C_Str()) == "BLEND") return formats::AlphaMode::kBlend;
    return formats::AlphaMode::kOpaque;
  }
  return opacity < 0.999f ? formats::AlphaMode::kBlend : formats::AlphaMode::kOpaque;
}

Result<int> texture_of(const aiScene& scene, const aiMaterial& material, const std::filesystem::path& folder,
                       std::vector<formats::ModelTexture>& textures, std::map<std::string, int>& loaded) {
  aiString path;
  if (material.GetTexture(aiTextureType_BASE_COLOR, 0, &path) != AI_SUCCESS &&
      material.GetTexture(aiTextureType_DIFFUSE, 0, &path) != AI_SUCCESS)
    return -1;
  const std::string key = path.C_Str();
  if (auto found = loaded.find(key); found != loaded.end()) return found->second;
  Result<formats::ModelTexture> texture = Error{""};
  if (const aiTexture* embedded = scene.GetEmbeddedTexture(path.C_Str())) {
    if (embedded->mHeight == 0) {
      const auto* data = reinterpret_cast<const std::uint8_t*>(embedded->pcData);
      texture = read_texture_bytes({data, embedded->mWidth}, "embedded." + std::string(embedded->achFormatHint));
    } else {
      formats::ModelTexture t;
      t.name = "embedded";
      t.width = embedded->mWidth;
      t.height = embedded->mHeight;
      for (std::uint32_t y = 0; y < t.height; ++y)  // aiTexel rows run from the top
        for (std::uint32_t x = 0; x < t.width; ++x) {
          const aiTexel& texel = embedded->pcData[(t.height - 1 - y) * t.width + x];
          t.rgba.insert(t.rgba.end(), {texel.r, texel.g, texel.b, texel.a});
        }
      texture = t;
    }
  } else {
    texture = read_texture_file((folder / key).string());
  }
  if (!texture) return Error{"material '" + std::string(material.GetName().C_Str()) + "': " + texture.error()};
  textures.push_back(std::move(*texture));
  loaded[key] = static_cast<int>(textures.size() - 1);
  return loaded[key];
}

Result<formats::ModelMaterial> material_of(const aiScene& scene, const aiMaterial& source,
                                           const std::filesystem::path& folder,
                                           std::vector<formats::ModelTexture>& textures,
                                           std::map<std::string, int>& loaded) {
  formats::ModelMaterial m;
  m.name = std::string(source.GetName().C_Str()).substr(0, 255);
  aiColor4D colour(0.8f, 0.8f, 0.8f, 1);
  if (source.Get(AI_MATKEY_BASE_COLOR, colour) != AI_SUCCESS) source.Get(AI_MATKEY_COLOR_DIFFUSE, colour);
  float opacity = 1;
  source.Get(AI_MATKEY_OPACITY, opacity);
  m.base_color = {colour.r, colour.g, colour.b, std::clamp(colour.a * opacity, 0.f, 1.f)};
  aiColor3D specular(0, 0, 0), emissive(0, 0, 0);
  source.Get(AI_MATKEY_COLOR_SPECULAR, specular);
  source.Get(AI_MATKEY_COLOR_EMISSIVE, emissive);
  m.specular = std::clamp((specular.r + specular.g + specular.b) / 3, 0.f, 1.f);
  m.emissive = {emissive.r, emissive.g, emissive.b};
  float shininess = 0;
  source.Get(AI_MATKEY_SHININESS, shininess);
  m.shininess = std::clamp(shininess, 0.f, 128.f);
  int two_sided = 0;
  source.Get(AI_MATKEY_TWOSIDED, two_sided);
  m.double_sided = two_sided != 0;
  m.alpha_mode = alpha_mode(source, m.base_color[3]);
  auto texture = texture_of(scene, source, folder, textures, loaded);
  if (!texture) return texture.take_error();
  m.texture = *texture;
  return m;
}

SourceMesh mesh_of(const aiMesh& mesh) {
  SourceMesh out;
  out.material = mesh.mMaterialIndex;
  for (unsigned i = 0; i < mesh.mNumVertices; ++i) {
    SourceVertex v;
    v.position = {mesh.mVertices[i].x, mesh.mVertices[i].y, mesh.mVertices[i].z};
    if (mesh.HasNormals()) v.normal = {mesh.mNormals[i].x, mesh.mNormals[i].y, mesh.mNormals[i].z};
    if (mesh.HasTextureCoords(0)) v.uv = {mesh.mTextureCoords[0][i].x, mesh.mTextureCoords[0][i].y};
    out.vertices.push_back(v);
  }
  for (unsigned f = 0; f < mesh.mNumFaces; ++f)
    if (mesh.mFaces[f].mNumIndices == 3)
      out.indices.insert(out.indices.end(), mesh.mFaces[f].mIndices, mesh.mFaces[f].mIndices + 3);
  return out;
}

void add_nodes(const aiNode& node, std::int32_t parent, SourceModel& model) {
  SourceNode out;
  out.name = std::string(node.mName.C_Str()).substr(0, 255);
  out.parent = parent;
  aiVector3D scale, position;
  aiQuaternion rotation;
  node.mTransformation.Decompose(scale, rotation, position);
  rotation.Normalize();
  out.translation_m = {position.x, position.y, position.z};
  out.rotation = {rotation.x, rotation.y, rotation.z, rotation.w};
  out.scale = {scale.x, scale.y, scale.z};
  for (unsigned m = 0; m < node.mNumMeshes; ++m)
    if (!model.meshes[node.mMeshes[m]].indices.empty()) out.meshes.push_back(node.mMeshes[m]);
  model.nodes.push_back(std::move(out));
  const auto self = static_cast<std::int32_t>(model.nodes.size() - 1);
  for (unsigned c = 0; c < node.mNumChildren; ++c) add_nodes(*node.mChildren[c], self, model);
}

}  // namespace

Result<SourceModel> import_model(const std::string& path, const SourceAxes& axes) {
  auto rotation = axes_rotation(axes);
  if (!rotation) return rotation.take_error();
  if (!(axes.scale_to_m > 0 && std::isfinite(axes.scale_to_m))) return Error{"the model scale must be positive"};
  if (!std::filesystem::is_regular_file(path)) return Error{"model " + path + " does not exist or is not a file"};
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  const aiScene* scene = importer.ReadFile(
      path, aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_SortByPType | aiProcess_ValidateDataStructure);
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    return Error{"model " + path + " cannot be read: " + std::string(importer.GetErrorString())};
  SourceModel model;
  model.name = std::filesystem::path(path).stem().string().substr(0, 255);
  std::vector<formats::ModelTexture> textures;
  std::map<std::string, int> loaded;
  const auto folder = std::filesystem::path(path).parent_path();
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    auto material = material_of(*scene, *scene->mMaterials[m], folder, textures, loaded);
    if (!material) return Error{"model " + path + ": " + material.error()};
    model.materials.push_back(std::move(*material));
  }
  if (model.materials.empty()) model.materials.push_back({});
  model.textures = std::move(textures);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) model.meshes.push_back(mesh_of(*scene->mMeshes[m]));
  SourceNode root;
  root.name = kSourceAxesNodeName;
  root.rotation = *rotation;
  const auto s = static_cast<float>(axes.scale_to_m);
  root.scale = {s, s, s};
  model.nodes.push_back(root);
  add_nodes(*scene->mRootNode, 0, model);
  if (model.triangle_count() == 0) return Error{"model " + path + " holds no triangles"};
  return model;
}

}  // namespace fvss::pipeline
