// OpenSceneGraph renders a lit triangle mesh under Xvfb (Mesa llvmpipe) and the PNG written
// from the frame shows it: the sphere covers the centre, the side facing the light is bright,
// the far side is dark, the corners keep the clear colour, and the PNG read back is the frame.
#include <gtest/gtest.h>

#include <osg/Geometry>
#include <osg/Geode>
#include <osg/Light>
#include <osg/LightSource>
#include <osg/Material>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <cmath>

#include "runtime/scene/offscreen_render.h"
#include "tests/support/shared_data.h"

namespace {

// A UV sphere of radius 1 as an indexed triangle mesh with per-vertex normals.
osg::ref_ptr<osg::Geometry> make_sphere_mesh(int rings, int segments) {
  osg::ref_ptr<osg::Vec3Array> vertices = new osg::Vec3Array;
  osg::ref_ptr<osg::DrawElementsUInt> triangles = new osg::DrawElementsUInt(GL_TRIANGLES);
  for (int r = 0; r <= rings; ++r) {
    const double lat = M_PI * (double(r) / rings - 0.5);
    for (int s = 0; s <= segments; ++s) {
      const double lon = 2 * M_PI * s / segments;
      vertices->push_back(osg::Vec3(std::cos(lat) * std::cos(lon), std::cos(lat) * std::sin(lon), std::sin(lat)));
    }
  }
  const int row = segments + 1;
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      const unsigned a = r * row + s, b = a + 1, c = a + row, d = c + 1;
      for (unsigned i : {a, b, d, a, d, c}) triangles->push_back(i);
    }
  osg::ref_ptr<osg::Geometry> geometry = new osg::Geometry;
  geometry->setVertexArray(vertices);
  geometry->setNormalArray(vertices, osg::Array::BIND_PER_VERTEX);  // unit sphere: normal = position
  geometry->addPrimitiveSet(triangles);
  return geometry;
}

osg::ref_ptr<osg::Group> make_lit_scene() {
  osg::ref_ptr<osg::Geode> geode = new osg::Geode;
  geode->addDrawable(make_sphere_mesh(32, 64));
  osg::ref_ptr<osg::Material> material = new osg::Material;
  material->setDiffuse(osg::Material::FRONT_AND_BACK, osg::Vec4(0.9f, 0.9f, 0.9f, 1.f));
  material->setAmbient(osg::Material::FRONT_AND_BACK, osg::Vec4(0.05f, 0.05f, 0.05f, 1.f));
  geode->getOrCreateStateSet()->setAttributeAndModes(material);

  // Directional light from the viewer's left (-x): the left half is lit, the right half dark.
  osg::ref_ptr<osg::Light> light = new osg::Light(0);
  light->setPosition(osg::Vec4(-1.f, 0.f, 0.f, 0.f));
  light->setDiffuse(osg::Vec4(1.f, 1.f, 1.f, 1.f));
  light->setAmbient(osg::Vec4(0.f, 0.f, 0.f, 1.f));
  osg::ref_ptr<osg::LightSource> source = new osg::LightSource;
  source->setLight(light);
  source->setReferenceFrame(osg::LightSource::ABSOLUTE_RF);
  osg::ref_ptr<osg::Group> root = new osg::Group;
  root->addChild(source);
  root->addChild(geode);
  root->getOrCreateStateSet()->setMode(GL_LIGHT0, osg::StateAttribute::ON);
  root->getOrCreateStateSet()->setMode(GL_LIGHTING, osg::StateAttribute::ON);
  return root;
}

struct Rgb {
  int r, g, b;
  int luminance() const { return (r + g + b) / 3; }
};

Rgb pixel(const osg::Image& image, int x, int y) {
  const unsigned char* p = image.data(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace

TEST(OffscreenRender, LitMeshShowsInThePng) {
  fvss::scene::OffscreenView view;
  view.width_px = 320;
  view.height_px = 240;
  view.clear_color = osg::Vec4(0.f, 0.f, 1.f, 1.f);  // pure blue background
  // Looking down -y at the sphere from 4 units away: x is right on screen, z is up.
  view.view = osg::Matrixd::lookAt(osg::Vec3d(0, -4, 0), osg::Vec3d(0, 0, 0), osg::Vec3d(0, 0, 1));
  view.projection = osg::Matrixd::perspective(45.0, 320.0 / 240.0, 0.5, 10.0);

  osg::ref_ptr<osg::Group> scene = make_lit_scene();
  const auto rendered = fvss::scene::render_offscreen(*scene, view);
  ASSERT_TRUE(rendered.ok()) << rendered.error();
  const osg::Image& image = *rendered.value();
  ASSERT_EQ(image.s(), 320);
  ASSERT_EQ(image.t(), 240);

  const Rgb corner = pixel(image, 2, 2);
  EXPECT_EQ(corner.b, 255);
  EXPECT_EQ(corner.r, 0);

  // Sphere's projected radius is about 0.26 of the height: probe well inside it.
  const Rgb lit = pixel(image, 160 - 62, 120);  // normal about 35 deg from the light
  const Rgb half_lit = pixel(image, 160 - 30, 120);
  const Rgb dark = pixel(image, 160 + 40, 120);
  EXPECT_GT(lit.luminance(), 150) << "the side facing the light is bright grey";
  EXPECT_GT(lit.luminance(), half_lit.luminance() + 30) << "Lambert shading falls off across the sphere";
  EXPECT_NEAR(lit.r, lit.b, 2) << "grey material, white light: no blue tint on the sphere";
  EXPECT_LT(dark.luminance(), 30) << "the far side gets ambient light only";

  const auto dir = fvss::test::scratch_dir("offscreen_render");
  const std::string png = (dir / "lit_sphere.png").string();
  ASSERT_TRUE(osgDB::writeImageFile(image, png));
  osg::ref_ptr<osg::Image> back = osgDB::readImageFile(png);
  ASSERT_TRUE(back.valid());
  ASSERT_EQ(back->s(), 320);
  ASSERT_EQ(back->t(), 240);
  for (int y : {2, 120}) {
    for (int x : {2, 120, 200}) {
      const Rgb a = pixel(image, x, y);
      const unsigned char* b = back->data(x, y);
      EXPECT_EQ(a.r, b[0]);
      EXPECT_EQ(a.g, b[1]);
      EXPECT_EQ(a.b, b[2]);
    }
  }
}
