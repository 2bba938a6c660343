#include "runtime/scene/culture_node.h"

#include <osg/LOD>
#include <osg/MatrixTransform>

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

namespace fvss::scene {

osg::ref_ptr<osg::Group> build_culture_node(const formats::TileCulture& culture, ModelLibrary& models,
                                            CultureStats* stats) {
  std::vector<Result<SharedModel>> shared;
  for (const formats::CultureModelRef& ref : culture.models) shared.push_back(models.get(ref.path));
  struct Cell {
    osg::ref_ptr<osg::LOD> lod;
    osg::ref_ptr<osg::Group> group;
    float range_m = 0;
  };
  // By cell and model: instances of one model share its visibility range.
  std::map<std::tuple<long, long, std::uint16_t>, Cell> cells;
  CultureStats counted;
  for (const formats::CultureInstance& instance : culture.instances) {
    const Result<SharedModel>& model = shared[instance.model];
    if (!model) {
      ++counted.missing;
      continue;
    }
    const std::tuple<long, long, std::uint16_t> key{std::lround(std::floor(instance.position_m[0] / kCultureCell_m)),
                                                    std::lround(std::floor(instance.position_m[1] / kCultureCell_m)),
                                                    instance.model};
    Cell& cell = cells[key];
    if (!cell.group) {
      cell.group = new osg::Group;
      cell.lod = new osg::LOD;
      cell.lod->setCenterMode(osg::LOD::USER_DEFINED_CENTER);
      cell.lod->setCenter(osg::Vec3((std::get<0>(key) + 0.5) * kCultureCell_m, (std::get<1>(key) + 0.5) * kCultureCell_m,
                                    instance.position_m[2]));
      cell.range_m = culture.models[instance.model].visibility_range_m;
    }
    osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform(
        osg::Matrixd::scale(instance.scale[0], instance.scale[1], instance.scale[2]) *
        osg::Matrixd::rotate(instance.heading_rad, osg::Vec3d(0, 0, 1)) *
        osg::Matrixd::translate(instance.position_m[0], instance.position_m[1], instance.position_m[2]));
    placed->setDataVariance(osg::Object::STATIC);
    placed->addChild(model->node);
    cell.group->addChild(placed);
    ++counted.instances;
  }
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->setName("culture");
  // Instances are scaled unevenly (footprints): normals need renormalising for lighting.
  root->getOrCreateStateSet()->setMode(GL_NORMALIZE, osg::StateAttribute::ON);
  // An instance may be up to half a cell's diagonal from the cell's centre.
  const float reach = static_cast<float>(kCultureCell_m * std::sqrt(0.5));
  for (auto& [key, cell] : cells) {
    cell.lod->addChild(cell.group, 0, cell.range_m + reach);
    root->addChild(cell.lod);
  }
  if (stats) *stats = counted;
  return root;
}

}  // namespace fvss::scene
