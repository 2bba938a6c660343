#include "pipeline/ingest/crs_transforms.h"

#include <cpl_conv.h>

namespace fvss::pipeline {

std::string crs_key(const OGRSpatialReference& srs) {
  char* wkt = nullptr;
  const char* const options[] = {"FORMAT=WKT2_2019", nullptr};
  const bool exported = srs.exportToWkt(&wkt, options) == OGRERR_NONE && wkt && *wkt;
  std::string key = exported ? wkt : "";
  CPLFree(wkt);
  if (key.empty()) return key;
  for (int axis : srs.GetDataAxisToSRSAxisMapping()) {
    key += '|';
    key += std::to_string(axis);
  }
  return key;
}

Result<std::unique_ptr<OGRCoordinateTransformation>> CrsTransforms::between(const OGRSpatialReference& from,
                                                                            const OGRSpatialReference& to) {
  auto key = std::make_pair(crs_key(from), crs_key(to));
  if (key.first.empty() || key.second.empty()) {  // not expressible as WKT: never shared
    std::unique_ptr<OGRCoordinateTransformation> made(OGRCreateCoordinateTransformation(&from, &to));
    if (!made) return Error{"no transformation between the coordinate systems"};
    return made;
  }
  auto it = found_.find(key);
  if (it == found_.end()) {
    // The reverse of a pair already found is that operation run backwards (no second search).
    const auto reverse = found_.find({key.second, key.first});
    if (reverse != found_.end()) {
      std::unique_ptr<OGRCoordinateTransformation> inverse(reverse->second->GetInverse());
      if (inverse) it = found_.emplace(key, std::move(inverse)).first;
    }
  }
  if (it == found_.end()) {
    std::unique_ptr<OGRCoordinateTransformation> made(OGRCreateCoordinateTransformation(&from, &to));
    if (!made) return Error{"no transformation between the coordinate systems"};
    it = found_.emplace(std::move(key), std::move(made)).first;
  }
  std::unique_ptr<OGRCoordinateTransformation> copy(it->second->Clone());
  if (!copy) return Error{"a coordinate transformation could not be copied"};
  return copy;
}

}  // namespace fvss::pipeline
