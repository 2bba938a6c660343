// fvss-db export DB --format osgb|flt|gltf OUT: a database for other image generators.
//  osgb: OUT/root.osgb, an OpenSceneGraph PagedLOD tree that `osgviewer OUT/root.osgb` pages:
//        each tile's geometry (textured, BC1 kept compressed) sits in its parent's file with the
//        file of its own children (tiles/L_X_Y.osgb) as the finer range; culture as transforms
//        over ProxyNode references to OUT/models/*.osgb, one file per model.
//  flt:  one OpenFlight file per tile (OUT/tiles/L_X_Y.flt) with LOD records (the tile's own
//        geometry far, external references to its children's files near), culture as external
//        references with matrices to OUT/models/*.flt, textures as PNG files next to them
//        (OSG's OpenFlight writer keeps LOD and external references; it has no PagedLOD, and
//        writes trees as plain faces: it does not export billboards).
//  gltf: one binary glTF per tile (OUT/tiles/L_X_Y.glb), y up, its texture and the culture
//        models it uses embedded once (glTF has no external references), instances as nodes
//        sharing one mesh. OUT/tileset.json lists the tiles with their bounds and errors.
// The level switch distance of a tile is where its error projects to one pixel of a
// 1080-line, 60-degree display, plus the tile's radius.
#pragma once

#include <string>

#include "formats/result.h"

namespace fvss::pipeline {

enum class ExportFormat { kOsgb, kOpenFlight, kGltf };

struct ExportReport {
  std::size_t tiles = 0;
  std::size_t models = 0;
  std::size_t files = 0;
  std::size_t instances = 0;
};

// Fails with one line (unreadable database or tile, unwritable output). OUT must not exist or
// be empty; an export that fails leaves OUT without its root file.
Result<ExportReport> export_database(const std::string& database, ExportFormat format, const std::string& output);

}  // namespace fvss::pipeline
