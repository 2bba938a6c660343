#include "runtime/scene/model_library.h"

#include <osg/Billboard>
#include <osg/Geode>

#include "formats/model_codec.h"
#include "runtime/scene/model_node.h"

namespace fvss::scene {

namespace {

std::size_t array_bytes(const osg::Geometry& geometry) {
  std::size_t bytes = 0;
  for (const osg::Array* array : {geometry.getVertexArray(), geometry.getNormalArray(), geometry.getTexCoordArray(0)})
    if (array) bytes += array->getTotalDataSize();
  for (unsigned p = 0; p < geometry.getNumPrimitiveSets(); ++p)
    if (const auto* elements = dynamic_cast<const osg::DrawElements*>(geometry.getPrimitiveSet(p)))
      bytes += elements->getTotalDataSize();
  return bytes;
}

}  // namespace

SharedModel make_shared_model(const formats::Model& model, const std::string& name) {
  ModelGraph graph = build_model_graph(model, name);
  SharedModel shared;
  shared.kind = model.kind;
  for (const auto& geometry : graph.geometries) shared.geometry_bytes += array_bytes(*geometry);
  if (model.kind == formats::ModelKind::kBillboard) {
    osg::ref_ptr<osg::Billboard> billboard = new osg::Billboard;
    billboard->setMode(osg::Billboard::AXIAL_ROT);
    billboard->setAxis(osg::Vec3(0, 0, 1));
    billboard->setNormal(osg::Vec3(0, -1, 0));
    for (std::uint32_t mesh : model.nodes[0].lod_meshes[0]) billboard->addDrawable(graph.geometries[mesh], osg::Vec3());
    billboard->setName(name);
    shared.node = billboard;
  } else {
    shared.node = graph.root;
  }
  shared.node->setDataVariance(osg::Object::STATIC);
  return shared;
}

Result<SharedModel> ModelLibrary::get(const std::string& reference) {
  {
    std::lock_guard lock(mutex_);
    if (auto found = models_.find(reference); found != models_.end()) return found->second;
  }
  // Read and build outside the lock; should two workers race, the first one stored wins.
  Result<SharedModel> made = Error{""};
  auto bytes = reader_(reference);
  if (!bytes) {
    made = Error{bytes.error()};
  } else if (auto model = formats::decode_model(*bytes); !model) {
    made = Error{reference + ": " + model.error()};
  } else {
    made = make_shared_model(*model, reference);
  }
  std::lock_guard lock(mutex_);
  auto [it, inserted] = models_.emplace(reference, made);
  if (inserted && !it->second.ok()) new_errors_.push_back(it->second.error());
  return it->second;
}

std::size_t ModelLibrary::loaded_count() const {
  std::lock_guard lock(mutex_);
  std::size_t count = 0;
  for (const auto& [path, model] : models_) count += model.ok() ? 1 : 0;
  return count;
}

std::vector<std::string> ModelLibrary::take_new_errors() {
  std::lock_guard lock(mutex_);
  std::vector<std::string> errors;
  errors.swap(new_errors_);
  return errors;
}

}  // namespace fvss::scene
