#include "runtime/scene/hud_canvas.h"

#include <osgText/Font>

#include <cmath>
#include <filesystem>
#include <numbers>

namespace fvss::scene {

Canvas::Canvas()
    : geode_(new osg::Geode), geometry_(new osg::Geometry), vertices_(new osg::Vec3Array),
      colors_(new osg::Vec4Array), triangles_(new osg::DrawArrays(GL_TRIANGLES, 0, 0)) {
  geometry_->setDataVariance(osg::Object::DYNAMIC);
  geometry_->setUseDisplayList(false);
  geometry_->setUseVertexBufferObjects(true);
  geometry_->setVertexArray(vertices_);
  geometry_->setColorArray(colors_, osg::Array::BIND_PER_VERTEX);
  geometry_->addPrimitiveSet(triangles_);
  geode_->addDrawable(geometry_);
}

void Canvas::clear() {
  vertices_->clear();
  colors_->clear();
}

void Canvas::triangle(const osg::Vec2& a, const osg::Vec2& b, const osg::Vec2& c, const osg::Vec4& color) {
  vertices_->push_back(osg::Vec3(a, 0));
  vertices_->push_back(osg::Vec3(b, 0));
  vertices_->push_back(osg::Vec3(c, 0));
  colors_->insert(colors_->end(), 3, color);
}

void Canvas::fill_convex(const std::vector<osg::Vec2>& p, const osg::Vec4& color) {
  for (std::size_t i = 1; i + 1 < p.size(); ++i) triangle(p[0], p[i], p[i + 1], color);
}

void Canvas::fill_rect(float x0, float y0, float x1, float y1, const osg::Vec4& color) {
  fill_convex({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, color);
}

void Canvas::fill_disc(const osg::Vec2& c, float r, const osg::Vec4& color, int segments) {
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * std::numbers::pi_v<float> * i / segments, a1 = 2 * std::numbers::pi_v<float> * (i + 1) / segments;
    triangle(c, c + osg::Vec2(std::cos(a0), std::sin(a0)) * r, c + osg::Vec2(std::cos(a1), std::sin(a1)) * r, color);
  }
}

void Canvas::fill_ring(const osg::Vec2& c, float inner, float outer, const osg::Vec4& color, int segments) {
  for (int i = 0; i < segments; ++i) {
    const float a0 = 2 * std::numbers::pi_v<float> * i / segments, a1 = 2 * std::numbers::pi_v<float> * (i + 1) / segments;
    const osg::Vec2 d0(std::cos(a0), std::sin(a0)), d1(std::cos(a1), std::sin(a1));
    fill_convex({c + d0 * inner, c + d0 * outer, c + d1 * outer, c + d1 * inner}, color);
  }
}

void Canvas::line(const osg::Vec2& a, const osg::Vec2& b, float width, const osg::Vec4& color) {
  osg::Vec2 d = b - a;
  if (d.length2() == 0) return;
  d.normalize();
  const osg::Vec2 n(-d.y() * width / 2, d.x() * width / 2);
  fill_convex({a + n, a - n, b - n, b + n}, color);
}

void Canvas::commit() {
  triangles_->setCount(static_cast<GLsizei>(vertices_->size()));
  vertices_->dirty();
  colors_->dirty();
  geometry_->dirtyBound();
}

TextPool::TextPool(osg::ref_ptr<osgText::Font> font) : font_(std::move(font)), geode_(new osg::Geode) {}

void TextPool::clear() { used_ = 0; }

osgText::Text* TextPool::next() {
  if (used_ == texts_.size()) {
    osg::ref_ptr<osgText::Text> t = new osgText::Text;
    t->setDataVariance(osg::Object::DYNAMIC);
    t->setFont(font_);
    t->setCharacterSizeMode(osgText::Text::SCREEN_COORDS);
    t->setFontResolution(32, 32);
    texts_.push_back(t);
    geode_->addDrawable(t);
  }
  osgText::Text* t = texts_[used_++].get();
  t->setNodeMask(~0u);
  return t;
}

void TextPool::add(const osg::Vec2& position, const std::string& text, float size, const osg::Vec4& color,
                   osgText::Text::AlignmentType alignment, float rotation) {
  osgText::Text* t = next();
  if (t->getText().createUTF8EncodedString() != text) t->setText(text, osgText::String::ENCODING_UTF8);
  if (t->getCharacterHeight() != size) t->setCharacterSize(size);
  if (t->getColor() != color) t->setColor(color);
  if (t->getAlignment() != alignment) t->setAlignment(alignment);
  if (t->getPosition() != osg::Vec3(position, 0)) t->setPosition(osg::Vec3(position, 0));
  const osg::Quat q(rotation, osg::Vec3(0, 0, 1));
  if (t->getRotation() != q) t->setRotation(q);
  t->setDrawMode(osgText::Text::TEXT);
}

void TextPool::commit() {
  for (std::size_t i = used_; i < texts_.size(); ++i) texts_[i]->setNodeMask(0);
}

osg::ref_ptr<osgText::Font> hud_font(bool mono) {
  const std::filesystem::path dir = "/usr/share/fonts/truetype/dejavu";
  const std::filesystem::path file = dir / (mono ? "DejaVuSansMono-Bold.ttf" : "DejaVuSans-Bold.ttf");
  if (std::filesystem::exists(file))
    if (osg::ref_ptr<osgText::Font> font = osgText::readRefFontFile(file.string())) return font;
  return osgText::Font::getDefaultFont();
}

}  // namespace fvss::scene
