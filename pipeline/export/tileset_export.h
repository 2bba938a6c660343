// The 3D Tiles leg of database_export.h: OUT/tileset.json, an OGC 3D Tiles 1.1 tileset, and
// OUT/tiles/L_X_Y.glb, one content per tile (pipeline/export/tile_content.h), explicit children
// following our quadtree, refine REPLACE (a tile's children replace it).
//
// Placement on the globe: each tile's content is in its own east-north-up tangent frame, its
// vertices placed exactly through PROJ, and its `transform` (relative to its parent's, as 3D
// Tiles composes them) takes that frame to Earth-centred, Earth-fixed WGS-84. There is no
// single plane for the whole database, so no distortion grows toward its edges: what is left is
// float rounding of positions within a tile (under 1 mm for tiles up to 16 km) and the sag of a
// straight triangle edge against the curved Earth (L^2 / 8R: 2 cm for a 1 km edge, far under
// the coarse levels' budgets whose triangles are that long). tests/clients/tileset_client_test.cpp
// measures every exported vertex against PROJ's own placement of it (0.34 mm at worst for St
// Helens).
//
// Bounding volumes are boxes in the tile's frame enclosing its content and (3D Tiles' spatial
// coherence) its children's boxes. geometricError is the tile's measured error in metres
// (its recorded maximum vertical distance from the source data), raised to its children's
// when a child's is larger, so errors never grow toward the leaves; the tileset's is the data's
// height range (drawing nothing errs by the relief). Cesium refines a tile while
// geometricError * viewport height / (2 distance tan(fovy / 2)) exceeds its
// maximumScreenSpaceError (16 px by default); fvss-fly switches where the error is one pixel
// of a 1080-line, 60-degree display, which is Cesium at maximumScreenSpaceError 1 on such a
// display (the default 16 shows tiles 16 times nearer before refining them).
#pragma once

#include <filesystem>

#include "formats/database.h"
#include "formats/result.h"
#include "pipeline/export/database_export.h"

namespace fvss::pipeline::exporting {

// Writes tileset.json last (atomically): a failed export leaves no tileset.
Status export_tileset(const formats::Database& db, const std::filesystem::path& out, ExportReport& report);

}  // namespace fvss::pipeline::exporting
