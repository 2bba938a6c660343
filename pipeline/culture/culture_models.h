// The shared culture models a database's tiles refer to (models/ under the database): a few
// building types and two tree billboards, generated here so every database has them. Each is
// one .fvm file; tiles hold only instances (formats/culture_section.h).
//
// Buildings: origin at the centre of the footprint on the ground, x along the long side, the
// nominal footprint and height given below (an instance's scale stretches them to a real
// footprint). Trees: billboards (formats::ModelKind::kBillboard) whose quad stands in the x-z
// plane, base at the origin.
#pragma once

#include <string>
#include <vector>

#include "formats/culture_section.h"
#include "pipeline/model/source_model.h"

namespace fvss::pipeline {

enum class CultureModelId { kHouse, kApartmentBlock, kTower, kWarehouse, kBroadleafTree, kConiferTree, kCount };

struct CultureModelInfo {
  CultureModelId id;
  const char* path;        // under the database: "models/house.fvm"
  formats::CultureKind kind;
  float length_m;          // along x
  float width_m;           // along y
  float height_m;
};

const std::vector<CultureModelInfo>& culture_model_catalogue();
const CultureModelInfo& culture_model_info(CultureModelId id);

SourceModel make_culture_model(CultureModelId id);

}  // namespace fvss::pipeline
