#include "runtime/terrain/terrain_shading.h"

#include <osg/Geode>
#include <osg/Program>
#include <osg/Shader>
#include <osg/Texture2D>

#include <cmath>
#include <string>

#include "runtime/terrain/field_pattern.h"

namespace fvss::terrain {
namespace {

constexpr int kPatternTexels = 1024;  // 4 m texels: a strip 35 m wide is 9 texels
constexpr unsigned kPatternSeed = 1;

// The haze as in scene::Haze::mean_extinction_per_m; fvss_haze = (beta, ground, scale height,
// eye height). The mean extinction depends on the heights only and varies slowly over a
// triangle: per vertex; the distance and the exponential per fragment.
std::string vertex_shader() {
  return R"(#version 120
uniform vec2 fvss_detail_offset;
uniform vec4 fvss_haze;
varying vec3 v_eye;
varying float v_extinction;
varying vec2 v_detail;
varying vec3 v_light;
void main() {
  vec4 eye = gl_ModelViewMatrix * gl_Vertex;
  v_eye = eye.xyz;
  float za = (fvss_haze.w - fvss_haze.y) / fvss_haze.z;
  float zb = (gl_Vertex.z - fvss_haze.y) / fvss_haze.z;  // tiles are placed by a horizontal shift
  float dz = za - zb;
  v_extinction = fvss_haze.x * (abs(dz) < 1e-3 ? exp(-0.5 * (za + zb)) : (exp(-zb) - exp(-za)) / dz);
  v_detail = (gl_Vertex.xy + fvss_detail_offset) * )" +
         std::to_string(1.0 / kFieldPatternPeriodM) + R"(;
  gl_TexCoord[0] = gl_MultiTexCoord0;
  vec3 n = normalize(gl_NormalMatrix * gl_Normal);
  float sun = max(dot(n, normalize(gl_LightSource[0].position.xyz)), 0.0);
  v_light = gl_LightModel.ambient.rgb + gl_LightSource[0].diffuse.rgb * sun;
  gl_FrontColor = gl_Color;
  gl_Position = gl_ProjectionMatrix * eye;
}
)";
}

const char* kFragmentShader = R"(#version 120
uniform sampler2D fvss_base;
uniform sampler2D fvss_detail;
uniform bool fvss_textured;
varying vec3 v_eye;
varying float v_extinction;
varying vec2 v_detail;
varying vec3 v_light;
void main() {
  vec3 base = fvss_textured ? texture2D(fvss_base, gl_TexCoord[0].st).rgb : gl_Color.rgb;
  float farmland = clamp((base.g - base.b) * 5.0 - 0.15, 0.0, 1.0);
  // 0.535: the luminance of the unshaded lowland tint (pipeline/texture/terrain_texture.cpp).
  vec3 field = texture2D(fvss_detail, v_detail, -1.0).rgb * (dot(base, vec3(0.2126, 0.7152, 0.0722)) / 0.535);
  vec3 colour = mix(base, field, 0.8 * farmland) * v_light;
  float seen = exp(-v_extinction * length(v_eye));
  gl_FragColor = vec4(mix(gl_Fog.color.rgb, colour, seen), 1.0);
}
)";

}  // namespace

osg::ref_ptr<osg::StateSet> make_surface_state() {
  osg::ref_ptr<osg::Program> program = new osg::Program;
  program->setName("fvss terrain surface");
  program->addShader(new osg::Shader(osg::Shader::VERTEX, vertex_shader()));
  program->addShader(new osg::Shader(osg::Shader::FRAGMENT, kFragmentShader));
  osg::ref_ptr<osg::Texture2D> pattern = new osg::Texture2D(make_field_pattern(kPatternTexels, kPatternSeed));
  pattern->setWrap(osg::Texture::WRAP_S, osg::Texture::REPEAT);
  pattern->setWrap(osg::Texture::WRAP_T, osg::Texture::REPEAT);
  pattern->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
  pattern->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
  pattern->setUseHardwareMipMapGeneration(true);
  osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
  state->setAttributeAndModes(program);
  state->setTextureAttribute(1, pattern);
  state->addUniform(new osg::Uniform("fvss_base", 0));
  state->addUniform(new osg::Uniform("fvss_detail", 1));
  return state;
}

void shade_tile(osg::MatrixTransform& tile_node, const formats::TileHeader& tile, bool textured, osg::StateSet* surface) {
  for (unsigned c = 0; c < tile_node.getNumChildren(); ++c)
    if (osg::Geode* geode = tile_node.getChild(c)->asGeode()) {
      geode->setStateSet(surface);
      break;  // the first geode is the surface (build_tile_node); culture follows it
    }
  // In double, then the small remainder in float: the pattern stays continuous across tiles
  // however far the tile is from the frame's origin.
  const double p = kFieldPatternPeriodM;
  const auto wrap = [p](double v) { return static_cast<float>(v - std::floor(v / p) * p); };
  osg::StateSet* state = tile_node.getOrCreateStateSet();
  state->addUniform(new osg::Uniform("fvss_detail_offset", osg::Vec2(wrap(tile.origin_x_m), wrap(tile.origin_y_m))));
  state->addUniform(new osg::Uniform("fvss_textured", textured));
}

}  // namespace fvss::terrain
