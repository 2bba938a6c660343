// Models from other tools: the Kitty Hawk written by assimp's own exporters (glTF binary,
// Collada, OBJ) comes back through `import_model` with its triangles, names and hierarchy; a
// parts map makes its nodes move; bad files and maps are one clear error; and `fvss-db model`
// does it from the command line.
#include <gtest/gtest.h>

#include <assimp/scene.h>

#include <assimp/Exporter.hpp>
#include <filesystem>
#include <fstream>

#include "formats/model_codec.h"
#include "pipeline/model/assimp_import.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/model/node_transforms.h"
#include "pipeline/model/part_map.h"
#include "tests/support/process.h"
#include "tests/support/shared_data.h"

using namespace fvss;

namespace {

// The SourceModel as an aiScene (y-up as glTF wants: the model's z up becomes y, x forward
// becomes z), each node with its meshes, so assimp's exporters can write it.
aiScene* to_assimp(const pipeline::SourceModel& model) {
  auto* scene = new aiScene;
  scene->mNumMaterials = static_cast<unsigned>(model.materials.size());
  scene->mMaterials = new aiMaterial*[scene->mNumMaterials];
  for (unsigned m = 0; m < scene->mNumMaterials; ++m) {
    scene->mMaterials[m] = new aiMaterial;
    const auto& c = model.materials[m].base_color;
    aiColor4D colour(c[0], c[1], c[2], c[3]);
    scene->mMaterials[m]->AddProperty(&colour, 1, AI_MATKEY_COLOR_DIFFUSE);
    aiString name(model.materials[m].name);
    scene->mMaterials[m]->AddProperty(&name, AI_MATKEY_NAME);
  }
  scene->mNumMeshes = static_cast<unsigned>(model.meshes.size());
  scene->mMeshes = new aiMesh*[scene->mNumMeshes];
  auto y_up = [](const pipeline::Vec3f& p) { return aiVector3D(p[1], p[2], p[0]); };  // (left, up, forward)
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const auto& source = model.meshes[m];
    auto* mesh = new aiMesh;
    mesh->mMaterialIndex = source.material;
    mesh->mPrimitiveTypes = aiPrimitiveType_TRIANGLE;
    mesh->mNumVertices = static_cast<unsigned>(source.vertices.size());
    mesh->mVertices = new aiVector3D[mesh->mNumVertices];
    mesh->mNormals = new aiVector3D[mesh->mNumVertices];
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      mesh->mVertices[v] = y_up(source.vertices[v].position);
      mesh->mNormals[v] = y_up(source.vertices[v].normal);
    }
    mesh->mNumFaces = static_cast<unsigned>(source.indices.size() / 3);
    mesh->mFaces = new aiFace[mesh->mNumFaces];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      mesh->mFaces[f].mNumIndices = 3;
      mesh->mFaces[f].mIndices = new unsigned[3]{source.indices[3 * f], source.indices[3 * f + 1], source.indices[3 * f + 2]};
    }
    scene->mMeshes[m] = mesh;
  }
  std::vector<aiNode*> nodes;
  for (const auto& source : model.nodes) {
    auto* node = new aiNode(source.name);
    node->mNumMeshes = static_cast<unsigned>(source.meshes.size());
    node->mMeshes = new unsigned[node->mNumMeshes];
    for (unsigned k = 0; k < node->mNumMeshes; ++k) node->mMeshes[k] = source.meshes[k];
    nodes.push_back(node);
  }
  scene->mRootNode = new aiNode("root");
  std::vector<std::vector<aiNode*>> children(nodes.size() + 1);
  for (std::size_t n = 0; n < nodes.size(); ++n)
    children[model.nodes[n].parent < 0 ? nodes.size() : static_cast<std::size_t>(model.nodes[n].parent)].push_back(nodes[n]);
  for (std::size_t n = 0; n <= nodes.size(); ++n) {
    aiNode* parent = n == nodes.size() ? scene->mRootNode : nodes[n];
    if (!children[n].empty()) parent->addChildren(static_cast<unsigned>(children[n].size()), children[n].data());
  }
  return scene;
}

std::string export_aircraft(const std::string& format, const std::string& path) {
  std::unique_ptr<aiScene> scene(to_assimp(pipeline::make_kitty_hawk()));
  Assimp::Exporter exporter;
  if (exporter.Export(scene.get(), format, path) != AI_SUCCESS) return exporter.GetErrorString();
  return "";
}

const char* kPartsJson = R"({
  "axes": { "forward": "+z", "up": "+y" },
  "parts": {
    "propeller": { "channel": "propeller", "axis": [1, 0, 0], "pivot": [2.74, 0, 0] },
    "gear_left": { "channel": "gear", "index": 1, "axis": [1, 0, 0], "pivot": [-0.35, 1.7, -0.5],
                   "offset_deg": -85, "gain_deg": 85, "min_deg": -85, "max_deg": 0 },
    "door": { "channel": "door", "axis": [1, 0, 0], "pivot": [0, 0, 1.05], "gain_deg": 70, "min_deg": 0, "max_deg": 70 }
  }
})";

}  // namespace

TEST(ModelImport, ReadsWhatAssimpsExportersWrite) {
  const auto dir = test::scratch_dir("model_import_formats");
  const std::size_t triangles = pipeline::make_kitty_hawk().triangle_count();
  for (const auto& [format, file] : {std::pair{"glb2", "kh.glb"}, std::pair{"collada", "kh.dae"}, std::pair{"obj", "kh.obj"}}) {
    const std::string path = (dir / file).string();
    ASSERT_EQ(export_aircraft(format, path), "") << format;
    auto model = pipeline::import_model(path, {});
    ASSERT_TRUE(model.ok()) << format << ": " << model.error();
    EXPECT_EQ(model->triangle_count(), triangles) << format;
    const pipeline::Bounds bounds = pipeline::model_bounds(*model);
    EXPECT_NEAR(bounds.radius_m, 5.2, 0.3) << format << ": a 10 m span keeps its size through axes and units";
    if (std::string(format) == "obj") continue;  // OBJ has groups of faces, no node names
    bool found_propeller = false;
    for (const auto& node : model->nodes) found_propeller = found_propeller || node.name == "propeller";
    EXPECT_TRUE(found_propeller) << format << " keeps node names";
  }
}

TEST(ModelImport, AxesAreTurnedIntoTheModelFrame) {
  const auto dir = test::scratch_dir("model_import_axes");
  const std::string path = (dir / "kh.glb").string();
  ASSERT_EQ(export_aircraft("glb2", path), "");
  auto model = pipeline::import_model(path, {});
  ASSERT_TRUE(model.ok()) << model.error();
  const auto world = pipeline::world_matrices(*model);
  double max_y = -1e9, max_x = -1e9;
  for (std::size_t n = 0; n < model->nodes.size(); ++n)
    for (std::uint32_t m : model->nodes[n].meshes)
      for (const auto& v : model->meshes[m].vertices) {
        const auto p = pipeline::transform_point(world[n], {v.position[0], v.position[1], v.position[2]});
        max_y = std::max(max_y, p[1]);
        max_x = std::max(max_x, p[0]);
      }
  EXPECT_NEAR(max_y, 5.0, 0.02) << "the left wing tip is at +y again";
  EXPECT_NEAR(max_x, 2.99, 0.02) << "the spinner's tip is at +x again";
}

TEST(PartMap, MakesTheNamedNodesMoveAboutTheGivenPivots) {
  const auto dir = test::scratch_dir("model_import_parts");
  const std::string path = (dir / "kh.glb").string();
  ASSERT_EQ(export_aircraft("glb2", path), "");
  auto model = pipeline::import_model(path, {});
  ASSERT_TRUE(model.ok()) << model.error();
  auto map = pipeline::parse_part_map(kPartsJson, "parts.json");
  ASSERT_TRUE(map.ok()) << map.error();
  ASSERT_TRUE(pipeline::apply_part_map(*map, *model, path).ok());
  const auto world = pipeline::world_matrices(*model);
  for (std::size_t n = 0; n < model->nodes.size(); ++n) {
    const auto& node = model->nodes[n];
    if (node.name != "gear_left") continue;
    EXPECT_EQ(node.motion.channel, formats::PartChannel::kGear);
    EXPECT_EQ(node.motion.channel_index, 1);
    EXPECT_NEAR(node.motion.offset, -85 * M_PI / 180, 1e-6);
    // The pivot, given in the model frame, is stored in the node's frame: mapped back, it is
    // the given point again.
    const auto p = pipeline::transform_point(world[n], {node.motion.pivot_m[0], node.motion.pivot_m[1], node.motion.pivot_m[2]});
    EXPECT_NEAR(p[0], -0.35, 1e-5);
    EXPECT_NEAR(p[1], 1.7, 1e-5);
    EXPECT_NEAR(p[2], -0.5, 1e-5);
    const auto a = pipeline::transform_direction(world[n], {node.motion.axis[0], node.motion.axis[1], node.motion.axis[2]});
    EXPECT_NEAR(a[0] / std::hypot(a[0], a[1], a[2]), 1.0, 1e-5);
  }
  auto optimised = pipeline::optimise_model(*model);
  ASSERT_TRUE(optimised.ok()) << optimised.error();
  int moving = 0;
  for (const auto& node : optimised->model.nodes) moving += node.motion.channel != formats::PartChannel::kNone;
  EXPECT_EQ(moving, 3);
}

TEST(PartMap, ErrorsNameTheFieldOrTheMissingNode) {
  const struct {
    const char* json;
    const char* expect;
  } cases[] = {
      {"{", "is not valid JSON"},
      {R"({"parts": {"propeller": {"axis": [1, 0, 0]}}})", "parts.propeller.channel"},
      {R"({"parts": {"propeller": {"channel": "wheel", "axis": [1, 0, 0]}}})", "'wheel' is not one of"},
      {R"({"parts": {"propeller": {"channel": "propeller", "axis": [1, 0]}}})", "parts.propeller.axis"},
      {R"({"parts": {"door": {"channel": "door", "axis": [1, 0, 0], "min_deg": 0}}})", "both min and max"},
      {R"({"axes": {"forward": 3}, "parts": {}})", "axes.forward"},
  };
  for (const auto& c : cases) {
    auto map = pipeline::parse_part_map(c.json, "m.json");
    ASSERT_FALSE(map.ok()) << c.json;
    EXPECT_NE(map.error().find(c.expect), std::string::npos) << map.error();
    EXPECT_NE(map.error().find("m.json"), std::string::npos) << map.error();
  }
  auto map = pipeline::parse_part_map(R"({"parts": {"Prop01": {"channel": "propeller", "axis": [1, 0, 0]}}})", "m.json");
  ASSERT_TRUE(map.ok());
  pipeline::SourceModel model = pipeline::make_kitty_hawk();
  const auto applied = pipeline::apply_part_map(*map, model, "kh.glb");
  ASSERT_FALSE(applied.ok());
  EXPECT_NE(applied.error().find("has no node 'Prop01'"), std::string::npos) << applied.error();
  EXPECT_NE(applied.error().find("propeller"), std::string::npos) << "the error lists the nodes there are";
}

TEST(ModelImport, UnreadableModelsAreOneClearError) {
  const auto dir = test::scratch_dir("model_import_bad");
  const std::string garbage = (dir / "broken.glb").string();
  std::ofstream(garbage) << "glTF this is not";
  const std::string empty = (dir / "empty.obj").string();
  std::ofstream(empty) << "# an OBJ with no faces\nv 0 0 0\n";
  for (const auto& [path, expect] : {std::pair{garbage, "cannot be read"}, std::pair{empty, "empty.obj"},
                                     std::pair{(dir / "absent.fbx").string(), "does not exist"}}) {
    auto model = pipeline::import_model(path, {});
    ASSERT_FALSE(model.ok()) << path;
    EXPECT_NE(model.error().find(expect), std::string::npos) << model.error();
    EXPECT_EQ(model.error().find('\n'), std::string::npos) << model.error();
  }
  auto axes = pipeline::import_model(garbage, {"+q", "+y", 1});
  ASSERT_FALSE(axes.ok());
  EXPECT_NE(axes.error().find("forward axis '+q'"), std::string::npos) << axes.error();
}

TEST(ModelCommand, WritesTheDefaultAircraftAndImportsAMappedModel) {
  const auto dir = test::scratch_dir("model_command");
  const std::string aircraft = (dir / "kitty_hawk.fvm").string();
  auto made = test::run_process(FVSS_DB_EXE, {"model", "--default-aircraft", aircraft});
  ASSERT_EQ(made.exit_code, 0) << made.err;
  EXPECT_NE(made.out.find("vertex cache order"), std::string::npos) << "the per-step figures are printed";
  EXPECT_NE(made.out.find("LOD 1"), std::string::npos);
  std::ifstream in(aircraft, std::ios::binary);
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), {});
  EXPECT_TRUE(formats::decode_model(bytes).ok());

  const std::string glb = (dir / "kh.glb").string(), parts = (dir / "parts.json").string();
  ASSERT_EQ(export_aircraft("glb2", glb), "");
  std::ofstream(parts) << kPartsJson;
  const std::string imported = (dir / "imported.fvm").string();
  auto converted = test::run_process(FVSS_DB_EXE, {"model", glb, imported, "--parts", parts, "--quiet"});
  ASSERT_EQ(converted.exit_code, 0) << converted.err;
  EXPECT_EQ(converted.out, "");
  EXPECT_TRUE(std::filesystem::exists(imported));
}

TEST(ModelCommand, BadInputIsOneLineAndNoOutput) {
  const auto dir = test::scratch_dir("model_command_bad");
  const std::string garbage = (dir / "broken.dae").string(), out = (dir / "out.fvm").string();
  std::ofstream(garbage) << "<COLLADA oops";
  const std::string glb = (dir / "kh.glb").string(), parts = (dir / "parts.json").string();
  ASSERT_EQ(export_aircraft("glb2", glb), "");
  std::ofstream(parts) << R"({"parts": {"Propeller_01": {"channel": "propeller", "axis": [1, 0, 0]}}})";
  const std::vector<std::vector<std::string>> runs = {
      {"model", garbage, out}, {"model", glb, out, "--parts", parts}, {"model", glb}, {"model", glb, out, "--up", "+w"}};
  for (const auto& args : runs) {
    auto run = test::run_process(FVSS_DB_EXE, args);
    EXPECT_NE(run.exit_code, 0);
    EXPECT_EQ(test::count_lines(run.err), 1) << run.err;
    EXPECT_EQ(run.err.rfind("fvss-db: error: ", 0), 0u) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << "nothing written on failure";
  }
}
