// Immediate-mode drawing for the flight information on screen: each frame the HUD clears a
// Canvas (coloured triangles in window pixels, origin bottom-left) and a TextPool, draws what it
// shows, and commits. Lines are thin quads, so their width does not depend on the GL driver.
// Changed only from the update traversal; the drawables are DYNAMIC for the draw thread's sake.
#pragma once

#include <osg/Geode>
#include <osg/Geometry>
#include <osg/ref_ptr>
#include <osgText/Font>
#include <osgText/Text>

#include <string>
#include <vector>

namespace fvss::scene {

class Canvas {
 public:
  Canvas();
  osg::Geode* node() const { return geode_.get(); }

  void clear();
  void fill_convex(const std::vector<osg::Vec2>& polygon, const osg::Vec4& color);  // a fan from polygon[0]
  void fill_rect(float x0, float y0, float x1, float y1, const osg::Vec4& color);
  void fill_disc(const osg::Vec2& centre, float radius, const osg::Vec4& color, int segments = 48);
  void fill_ring(const osg::Vec2& centre, float inner, float outer, const osg::Vec4& color, int segments = 48);
  void line(const osg::Vec2& a, const osg::Vec2& b, float width, const osg::Vec4& color);
  void commit();

 private:
  void triangle(const osg::Vec2& a, const osg::Vec2& b, const osg::Vec2& c, const osg::Vec4& color);

  osg::ref_ptr<osg::Geode> geode_;
  osg::ref_ptr<osg::Geometry> geometry_;
  osg::ref_ptr<osg::Vec3Array> vertices_;
  osg::ref_ptr<osg::Vec4Array> colors_;
  osg::ref_ptr<osg::DrawArrays> triangles_;
};

class TextPool {
 public:
  explicit TextPool(osg::ref_ptr<osgText::Font> font);
  osg::Geode* node() const { return geode_.get(); }

  void clear();
  void add(const osg::Vec2& position, const std::string& text, float size_px, const osg::Vec4& color,
           osgText::Text::AlignmentType alignment = osgText::Text::LEFT_BASE_LINE, float rotation_rad = 0);
  void commit();

 private:
  osgText::Text* next();

  osg::ref_ptr<osgText::Font> font_;
  osg::ref_ptr<osg::Geode> geode_;
  std::vector<osg::ref_ptr<osgText::Text>> texts_;
  std::size_t used_ = 0;
};

// DejaVu Sans (Mono when `mono`) from fonts-dejavu-core, or OpenSceneGraph's built-in font.
osg::ref_ptr<osgText::Font> hud_font(bool mono);

}  // namespace fvss::scene
