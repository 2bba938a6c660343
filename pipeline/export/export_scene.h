// OpenSceneGraph nodes of a database's contents, for the osgb and OpenFlight exports: a tile's
// mesh (skirts included) with its texture, its culture as transforms over external references
// to the shared model files (osg::ProxyNode: one file, many tiles), and a model file's graph.
// The pipeline's own OSG, for writing files others read; the runtime builds its own graph.
#pragma once

#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <functional>
#include <string>

#include "formats/culture_section.h"
#include "formats/model.h"
#include "formats/tile.h"

namespace fvss::pipeline::exporting {

// How textures travel: kept BC1-compressed in the file (osgb), or decoded to RGB images named
// `file_name` (relative to the file that refers to them) for a writer that references texture
// files (OpenFlight), which the caller writes with write_texture_png.
enum class TextureForm { kEmbeddedBc1, kReferencedFile };

struct TextureRef {
  TextureForm form = TextureForm::kEmbeddedBc1;
  std::string file_name;  // for kReferencedFile
};

// The tile's mesh at its origin: a MatrixTransform (double precision) over a Geode. The
// texture is applied when the tile has a TEXR section.
osg::ref_ptr<osg::MatrixTransform> tile_node(const formats::Tile& tile, const TextureRef& texture);

// The tile's decoded base-level texture as an RGB image, or null without a TEXR section.
osg::ref_ptr<osg::Image> tile_texture_image(const formats::Tile& tile);

// Culture instances (tile-local) as transforms over external references. `model_file` maps a
// model's database path ("models/house.fvm") to the exported file the reference names.
// `shared` true: one ProxyNode per model, under every transform of its instances (osgb keeps
// the sharing); false: one ProxyNode per instance (the OpenFlight writer emits one external
// reference record for each visit either way).
osg::ref_ptr<osg::Group> culture_node(const formats::TileCulture& culture,
                                      const std::function<std::string(const std::string&)>& model_file, bool shared);

// A model file's graph: an osg::LOD over its levels (when it has several), named transforms
// for its nodes at their rest pose, materials, textures decoded to RGBA images.
osg::ref_ptr<osg::Node> model_node(const formats::Model& model);

}  // namespace fvss::pipeline::exporting
