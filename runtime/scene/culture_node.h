// A tile's CULT section as OpenSceneGraph draws it: every instance an osg::MatrixTransform over
// its model's one shared graph (ModelLibrary), trees over a shared osg::Billboard that turns
// to the eye. Instances are grouped in 1 km cells, each an osg::LOD that drops it beyond its
// models' visibility range (plus the cell's reach), so culture has its own visibility, apart
// from the terrain's level of detail. Coordinates are tile-local (x, y from the tile's
// south-west corner, z above sea level), as under the tile's own transform.
#pragma once

#include <osg/Group>
#include <osg/ref_ptr>

#include "formats/culture_section.h"
#include "runtime/scene/model_library.h"

namespace fvss::scene {

inline constexpr double kCultureCell_m = 1000;

struct CultureStats {
  std::size_t instances = 0;
  std::size_t missing = 0;  // instances whose model could not be loaded
};

osg::ref_ptr<osg::Group> build_culture_node(const formats::TileCulture& culture, ModelLibrary& models,
                                            CultureStats* stats = nullptr);

}  // namespace fvss::scene
