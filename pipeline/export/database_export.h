// fvss-db export DB --format osgb|flt|3dtiles OUT: a database for other image generators, and
// fvss-db export MODEL.fvm --format glb OUT.glb: a model (the aircraft) for glTF tools.
//  osgb: OUT/root.osgb, an OpenSceneGraph PagedLOD tree that `osgviewer OUT/root.osgb` pages:
//        each tile's geometry (textured, BC1 kept compressed) sits in its parent's file with the
//        file of its own children (tiles/L_X_Y.osgb) as the finer range; culture as transforms
//        over ProxyNode references to OUT/models/*.osgb, one file per model.
//  flt:  one OpenFlight file per tile (OUT/tiles/L_X_Y.flt) with LOD records (the tile's own
//        geometry far, external references to its children's files near), culture as external
//        references with matrices to OUT/models/*.flt, textures as PNG files next to them
//        (OSG's OpenFlight writer keeps LOD and external references; it has no PagedLOD, and
//        writes trees as plain faces: it does not export billboards).
//  3dtiles: an OGC 3D Tiles 1.1 tileset for CesiumJS and other globe clients
//        (pipeline/export/tileset_export.h): OUT/tileset.json, one .glb per tile placed on
//        WGS-84, textures embedded, culture instanced (EXT_mesh_gpu_instancing).
// The level switch distance of a tile is where its error projects to one pixel of a
// 1080-line, 60-degree display, plus the tile's radius.
#pragma once

#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

enum class ExportFormat { kOsgb, kOpenFlight, k3dTiles };

struct ExportReport {
  std::size_t tiles = 0;
  std::size_t models = 0;
  std::size_t files = 0;
  std::size_t instances = 0;
};

// Fails with one line (unreadable database or tile, unwritable output). OUT must not exist or
// be empty; an export that fails leaves OUT without its root file.
Result<ExportReport> export_database(const std::string& database, ExportFormat format, const std::string& output);

// A model file as one binary glTF, its nodes named as its parts (pipeline/export/gltf_model.h).
// Fails with one line (unreadable model, unwritable output); OUT is written atomically.
Status export_model_glb(const std::string& model_file, const std::string& output);

}  // namespace fvss::pipeline
