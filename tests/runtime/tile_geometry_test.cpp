// A tile as OpenSceneGraph gets it: placed to the millimetre 10 000 km from the frame's origin
// (double transform, float offsets), where absolute float vertices would be off by a metre;
// every vertex, skirts included, with a unit normal matching the encoded one; 16-bit indices;
// and the paging camera recovered from an OSG view and projection.
#include <gtest/gtest.h>

#include <osg/Geode>
#include <osg/Geometry>

#include <cmath>

#include "formats/vertex_attributes.h"
#include "runtime/paging/tile_memory.h"
#include "runtime/terrain/osg_view.h"
#include "runtime/terrain/tile_geometry.h"
#include "tests/runtime/support/analytic_database.h"

namespace {

using fvss::formats::TileKey;

constexpr double kFarX = 1.0e7 + 0.37, kFarY = 2.0e7 + 0.71;  // far from the origin, off any float grid

fvss::test::AnalyticDatabase far_db() {
  fvss::test::AnalyticSpec spec;
  spec.origin_x_m = kFarX;
  spec.origin_y_m = kFarY;
  spec.levels = 4;
  spec.root_size_m = 5120;
  spec.height_m = [](double x, double y) { return fvss::test::hills_m(x - kFarX, y - kFarY); };
  return fvss::test::AnalyticDatabase(spec);
}

const osg::Geometry& geometry_of(const osg::MatrixTransform& node) {
  return *node.getChild(0)->asGeode()->getDrawable(0)->asGeometry();
}

// The bytes of the arrays and indices the geometry holds (what a GPU buffer receives).
std::uint64_t positions_bytes(const osg::Geometry& geometry) {
  std::uint64_t bytes = geometry.getVertexArray()->getTotalDataSize() + geometry.getNormalArray()->getTotalDataSize() +
                        geometry.getColorArray()->getTotalDataSize();
  const auto* elements = static_cast<const osg::DrawElements*>(geometry.getPrimitiveSet(0));
  return bytes + elements->getTotalDataSize();
}

}  // namespace

TEST(TileGeometry, PlacedToTheMillimetreFarFromTheOrigin) {
  const auto db = far_db();
  const fvss::formats::Tile& tile = db.tile({3, 5, 6});
  const auto node = fvss::terrain::build_tile_node(tile);
  const auto& positions = *static_cast<const osg::Vec3Array*>(geometry_of(*node).getVertexArray());
  ASSERT_EQ(positions.size(), tile.mesh.vertices.size());
  double worst_placed = 0, worst_naive = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto& v = tile.mesh.vertices[i];
    const double exact_x = tile.origin_x_m + v.u * tile.sample_spacing_m;
    const double exact_y = tile.origin_y_m + v.v * tile.sample_spacing_m;
    const osg::Vec3d world = osg::Vec3d(positions[i]) * node->getMatrix();  // as the cull traversal composes it
    worst_placed = std::max({worst_placed, std::abs(world.x() - exact_x), std::abs(world.y() - exact_y)});
    const float naive_x = static_cast<float>(exact_x);  // what absolute float vertices would hold
    worst_naive = std::max(worst_naive, std::abs(double(naive_x) - exact_x));
  }
  EXPECT_LT(worst_placed, 1e-3) << "metres";
  EXPECT_GT(worst_naive, 0.1) << "the test must sit where float alone fails";
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const auto& v = tile.mesh.vertices[i];
    EXPECT_NEAR(positions[i].z(), fvss::formats::vertex_height_m(tile.mesh, v), 1e-3);
  }
}

TEST(TileGeometry, HoldsEverySurfaceAndSkirtTriangleWithUnitNormals) {
  const auto db = far_db();
  const fvss::formats::Tile& tile = db.tile({2, 1, 3});
  ASSERT_GT(tile.mesh.indices.size(), tile.mesh.surface_index_count) << "the test database has skirts";
  const auto node = fvss::terrain::build_tile_node(tile);
  const osg::Geometry& geometry = geometry_of(*node);
  ASSERT_EQ(geometry.getNumPrimitiveSets(), 1u);
  const auto* elements = dynamic_cast<const osg::DrawElementsUShort*>(geometry.getPrimitiveSet(0));
  ASSERT_NE(elements, nullptr) << "16-bit indices for a small tile";
  ASSERT_EQ(elements->size(), tile.mesh.indices.size());
  for (std::size_t i = 0; i < elements->size(); ++i) ASSERT_EQ((*elements)[i], tile.mesh.indices[i]);
  EXPECT_TRUE(geometry.getUseVertexBufferObjects());
  EXPECT_FALSE(geometry.getUseDisplayList());
  const auto& normals = *static_cast<const osg::Vec3Array*>(geometry.getNormalArray());
  ASSERT_EQ(normals.size(), tile.mesh.vertices.size());
  for (const osg::Vec3& n : normals) {
    EXPECT_NEAR(n.length(), 1.0, 1e-5);
    EXPECT_GT(n.z(), 0.3) << "hills, no cliffs: normals point up";
  }
  EXPECT_EQ(fvss::paging::render_array_bytes(tile.mesh.vertices.size(), tile.mesh.indices.size()),
            positions_bytes(geometry));
}

TEST(TileGeometry, DrawsTheNormalsTheFormatDecodes) {
  // The runtime draws what formats/vertex_attributes.h says a vertex means, not its own copy.
  const auto db = far_db();
  const fvss::formats::Tile& tile = db.tile({2, 1, 3});
  const auto node = fvss::terrain::build_tile_node(tile);
  const auto& normals = *static_cast<const osg::Vec3Array*>(geometry_of(*node).getNormalArray());
  ASSERT_EQ(normals.size(), tile.mesh.vertices.size());
  for (std::size_t i = 0; i < normals.size(); ++i) {
    const auto n = fvss::formats::decode_oct_normal(tile.mesh.vertices[i].normal_oct);
    ASSERT_EQ(normals[i], osg::Vec3(n[0], n[1], n[2])) << "vertex " << i;
  }
}

TEST(OsgView, RecoversThePagingCameraFarFromTheOrigin) {
  const osg::Vec3d eye(kFarX + 100, kFarY - 50, 3000);
  const osg::Matrixd view = osg::Matrixd::lookAt(eye, eye + osg::Vec3d(0, 1, -1), osg::Vec3d(0, 0, 1));
  const osg::Matrixd projection = osg::Matrixd::perspective(40.0, 1.6, 2.0, 40000.0);
  const auto camera = fvss::terrain::view_camera(view, projection, 800);
  ASSERT_TRUE(camera.ok()) << camera.error();
  EXPECT_NEAR(camera->position_m.x, eye.x(), 1e-6);
  EXPECT_NEAR(camera->position_m.y, eye.y(), 1e-6);
  EXPECT_NEAR(camera->forward.y, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(camera->forward.z, -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(camera->up.z, std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(camera->vertical_fov_rad, 40 * M_PI / 180, 1e-9);
  EXPECT_NEAR(camera->aspect, 1.6, 1e-9);
  EXPECT_NEAR(camera->far_m, 40000, 1e-3);
  const auto ortho = fvss::terrain::view_camera(view, osg::Matrixd::ortho(-1, 1, -1, 1, 1, 10), 800);
  EXPECT_FALSE(ortho.ok());
}
