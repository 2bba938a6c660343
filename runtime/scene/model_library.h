// The shared models of a database (culture buildings and trees, under models/): each file is
// read, decoded and turned into its OpenSceneGraph graph once, the first time any tile refers
// to it, and every instance in every tile then shares that graph (one copy of the geometry in
// memory, many transforms). Thread-safe: tiles are built on the pager's worker threads. A file
// that cannot be read or decoded is reported once and its instances are left out.
#pragma once

#include <osg/Node>
#include <osg/ref_ptr>

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "formats/model.h"
#include "formats/result.h"

namespace fvss::scene {

// Reads the bytes of a file the database refers to (formats::Database::read_file).
using FileReader = std::function<Result<std::vector<std::uint8_t>>(const std::string& reference)>;

struct SharedModel {
  osg::ref_ptr<osg::Node> node;  // the model's graph (for a billboard: an osg::Billboard)
  formats::ModelKind kind = formats::ModelKind::kObject;
  std::size_t geometry_bytes = 0;  // vertex and index arrays of all its geometries
};

class ModelLibrary {
 public:
  explicit ModelLibrary(FileReader reader) : reader_(std::move(reader)) {}

  // The model at `reference`, or the error (also remembered, so it is read and reported once).
  Result<SharedModel> get(const std::string& reference);

  std::size_t loaded_count() const;
  // Errors met so far, one line each, for the viewer to show once.
  std::vector<std::string> take_new_errors();

 private:
  FileReader reader_;
  mutable std::mutex mutex_;
  std::map<std::string, Result<SharedModel>> models_;
  std::vector<std::string> new_errors_;
};

// A model file's graph for sharing: objects as their ModelGraph root, billboards as an
// osg::Billboard turning about z (its quad faces -y, formats::ModelKind::kBillboard).
SharedModel make_shared_model(const formats::Model& model, const std::string& name);

}  // namespace fvss::scene
