// The visual-content figures (`make bench`): what each model optimisation step saves
// (triangles, vertices, bytes, draw calls, ACMR, overdraw, overfetch) on the default Kitty Hawk
// and on the same aircraft imported from an OBJ (a triangle soup, as exporters write it); the
// level-of-detail chain; the terrain texture's size and quality in BC1 against PNG and JPEG on
// a real DEM tile (St Helens, 30 m); and culture memory with shared geometry against one copy
// per instance. The figures are printed once, then Google Benchmark times the steps (medians
// over the repetitions `make bench` asks for).
#include <benchmark/benchmark.h>

#include <gdal_priv.h>
#include <malloc.h>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osgDB/ReadFile>
#include <osgDB/Registry>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "formats/bc1.h"
#include "formats/culture_section.h"
#include "formats/model_codec.h"
#include "formats/texture_section.h"
#include "pipeline/culture/tile_culturist.h"
#include "pipeline/model/assimp_import.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/texture/bc1_encoder.h"
#include "pipeline/texture/terrain_texture.h"
#include "runtime/scene/culture_node.h"
#include "runtime/scene/model_library.h"
#include "runtime/scene/model_node.h"

using namespace fvss;
namespace fs = std::filesystem;

namespace {

// ---- the St Helens tile: 257 x 257 posts of 30 m from the real DEM ----

std::optional<pipeline::HeightGrid> st_helens_posts() {
  const fs::path path = fs::path(FVSS_SHARED_DATA_DIR) / "dem/usgsdem/SainteHelens.dem";
  GDALAllRegister();
  std::unique_ptr<GDALDataset> dataset(GDALDataset::Open(path.c_str(), GDAL_OF_RASTER | GDAL_OF_READONLY));
  if (!dataset) return std::nullopt;
  pipeline::HeightGrid grid;
  // 259 x 259 samples: the tile's 257 posts and a margin of one, from the DEM's middle.
  const int n = 259, x0 = (dataset->GetRasterXSize() - n) / 2, y0 = (dataset->GetRasterYSize() - n) / 2;
  grid.window = {-30, -30, 30, n, n};
  std::vector<float> rows(static_cast<std::size_t>(n) * n);
  if (dataset->GetRasterBand(1)->RasterIO(GF_Read, x0, y0, n, n, rows.data(), n, n, GDT_Float32, 0, 0) != CE_None)
    return std::nullopt;
  grid.heights_m.resize(rows.size());
  for (int j = 0; j < n; ++j)  // GDAL's first row is the north one; the grid's is the south
    std::copy_n(&rows[static_cast<std::size_t>(n - 1 - j) * n], n, &grid.heights_m[static_cast<std::size_t>(j) * n]);
  return grid;
}

const pipeline::TileFootprint kTile{0, 0, 7680};

double psnr(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int a_stride, int b_stride,
            std::size_t texels) {
  double sum = 0;
  for (std::size_t t = 0; t < texels; ++t)
    for (int c = 0; c < 3; ++c) {
      const double d = static_cast<double>(a[t * a_stride + c]) - b[t * b_stride + c];
      sum += d * d;
    }
  return 10 * std::log10(255.0 * 255 / (sum / (3.0 * texels)));
}

std::string encode_with(const char* extension, osg::Image& image, const char* options) {
  std::ostringstream out;
  osg::ref_ptr<osgDB::Options> opts = new osgDB::Options(options);
  osgDB::Registry::instance()->getReaderWriterForExtension(extension)->writeImage(image, out, opts.get());
  return out.str();
}

osg::ref_ptr<osg::Image> decode_with(const char* extension, const std::string& bytes) {
  std::istringstream in(bytes);
  return osgDB::Registry::instance()->getReaderWriterForExtension(extension)->readImage(in).takeImage();
}

struct TextureFigures {
  pipeline::RgbaImage base;
  std::string png, jpeg;
};

const TextureFigures& texture_figures() {
  static const TextureFigures figures = [] {
    TextureFigures f;
    auto posts = st_helens_posts();
    if (!posts) return f;
    f.base = *pipeline::bake_terrain_colours(*posts, kTile, {});
    osg::ref_ptr<osg::Image> image = new osg::Image;
    image->allocateImage(256, 256, 1, GL_RGB, GL_UNSIGNED_BYTE);
    for (std::size_t t = 0; t < 256 * 256; ++t)
      for (int c = 0; c < 3; ++c) image->data()[3 * t + c] = f.base.texels[4 * t + c];
    f.png = encode_with("png", *image, "");
    f.jpeg = encode_with("jpg", *image, "JPEG_QUALITY 85");
    return f;
  }();
  return figures;
}

void print_texture_figures() {
  const TextureFigures& f = texture_figures();
  if (f.base.texels.empty()) {
    std::printf("texture: ../shared/data/dem/usgsdem/SainteHelens.dem is absent: no texture figures\n\n");
    return;
  }
  const formats::TileTexture texture = pipeline::compress_tile_texture(f.base, kTile, formats::TextureOrigin::kBakedFromElevation);
  const auto section = formats::encode_texture_section(texture);
  const auto bc1 = formats::decode_bc1_level(texture.levels[0], 256, 256);
  const auto jpeg = decode_with("jpg", f.jpeg);
  std::vector<std::uint8_t> jpeg_rgb(jpeg->data(), jpeg->data() + 256 * 256 * 3);
  std::size_t bc1_bytes = 0;
  for (const auto& level : texture.levels) bc1_bytes += level.size();
  std::printf("terrain texture of a St Helens tile (256 x 256 texels of 30 m, baked tint + slope + hillshade):\n");
  std::printf("  BC1 + 8 mips:       %7zu bytes stored in TEXR (%zu texel bytes, zstd on top), GPU memory %zu bytes (4 bpp),"
              " PSNR %.2f dB, no decoding before upload\n",
              section.bytes.size(), bc1_bytes, bc1_bytes, psnr(bc1, f.base.texels, 4, 4, 256 * 256));
  std::printf("  PNG (lossless):     %7zu bytes for the base level only, GPU memory 262144 bytes as RGB8 + mips, decoded on"
              " the CPU first\n", f.png.size());
  std::printf("  JPEG quality 85:    %7zu bytes for the base level only, GPU memory 262144 bytes as RGB8 + mips, PSNR %.2f dB\n\n",
              f.jpeg.size(), psnr(jpeg_rgb, f.base.texels, 3, 4, 256 * 256));
}

// ---- models ----

const pipeline::SourceModel& obj_aircraft() {
  static const pipeline::SourceModel model = [] {
    // The parametric aircraft through OBJ: written by fvss's own glTF export route would keep
    // indices, so write the OBJ by hand as exporters of triangle soups do (one vertex per corner).
    const fs::path path = fs::path(FVSS_BENCH_SCRATCH_DIR) / "kitty_hawk_soup.obj";
    fs::create_directories(path.parent_path());
    std::FILE* out = std::fopen(path.c_str(), "w");
    const pipeline::SourceModel source = pipeline::make_kitty_hawk();
    std::size_t next = 1;
    for (const auto& node : source.nodes) {
      std::fprintf(out, "o %s\n", node.name.c_str());
      for (std::uint32_t m : node.meshes) {
        const auto& mesh = source.meshes[m];
        std::fprintf(out, "usemtl m%u\n", mesh.material);
        for (std::size_t i = 0; i < mesh.indices.size(); i += 3) {
          for (int k = 0; k < 3; ++k) {
            const auto& v = mesh.vertices[mesh.indices[i + k]];
            std::fprintf(out, "v %.5f %.5f %.5f\nvn %.4f %.4f %.4f\n", v.position[1], v.position[2], v.position[0],
                         v.normal[1], v.normal[2], v.normal[0]);
          }
          std::fprintf(out, "f %zu//%zu %zu//%zu %zu//%zu\n", next, next, next + 1, next + 1, next + 2, next + 2);
          next += 3;
        }
      }
    }
    std::fclose(out);
    auto imported = pipeline::import_model(path.string(), {});
    return imported.ok() ? std::move(*imported) : pipeline::SourceModel{};
  }();
  return model;
}

void print_model_figures(const char* title, const pipeline::SourceModel& source) {
  auto optimised = pipeline::optimise_model(source);
  if (!optimised) {
    std::printf("%s: %s\n", title, optimised.error().c_str());
    return;
  }
  std::printf("%s:\n%s\n", title, pipeline::format_report(*optimised).c_str());
}

// ---- culture memory ----

// Bytes the heap holds after `make` built a graph (and the graph, kept alive until measured).
template <class Make>
std::size_t heap_bytes_of(Make make) {
  malloc_trim(0);
  const std::size_t before = mallinfo2().uordblks;
  osg::ref_ptr<osg::Node> node = make();
  const std::size_t after = mallinfo2().uordblks;
  return after - before;
}

const formats::TileCulture& city_tile() {
  static const formats::TileCulture culture = [] {
    pipeline::CultureRules rules;
    rules.city = pipeline::CityCentre{"Shenyang", 0, 0};
    const pipeline::TileFootprint tile{-3840, -3840, 7680};
    pipeline::HeightGrid flat;
    flat.window = {-3870, -3870, 30, 259, 259};
    flat.heights_m.assign(259 * 259, 45.f);
    return *pipeline::tile_culture(
        pipeline::place_procedural_culture(flat, tile, rules, [](double, double) { return 45.0; }), tile, rules);
  }();
  return culture;
}

const std::map<std::string, formats::Model>& culture_models() {
  static const std::map<std::string, formats::Model> models = [] {
    std::map<std::string, formats::Model> m;
    auto made = pipeline::shared_culture_models();  // held: a range over *temporary would dangle
    for (auto& [path, model] : *made) m.emplace(path, model);
    return m;
  }();
  return models;
}

scene::ModelLibrary library() {
  return scene::ModelLibrary([](const std::string& path) -> Result<std::vector<std::uint8_t>> {
    return formats::encode_model(culture_models().at(path));
  });
}

// The same culture with one copy of its model's geometry per instance (what a database without
// instancing holds: Creator's flattened culture, or a glTF tile that copies meshes).
osg::ref_ptr<osg::Node> duplicated_culture() {
  osg::ref_ptr<osg::Group> root = new osg::Group;
  const formats::TileCulture& culture = city_tile();
  for (const auto& i : culture.instances) {
    const formats::Model& model = culture_models().at(culture.models[i.model].path);
    osg::ref_ptr<osg::MatrixTransform> placed = new osg::MatrixTransform(
        osg::Matrixd::scale(i.scale[0], i.scale[1], i.scale[2]) * osg::Matrixd::rotate(i.heading_rad, osg::Vec3d(0, 0, 1)) *
        osg::Matrixd::translate(i.position_m[0], i.position_m[1], i.position_m[2]));
    placed->addChild(scene::make_shared_model(model, "copy").node);
    root->addChild(placed);
  }
  return root;
}

void print_culture_figures() {
  const formats::TileCulture& culture = city_tile();
  auto lib = library();
  const std::size_t shared = heap_bytes_of([&] { return osg::ref_ptr<osg::Node>(scene::build_culture_node(culture, lib)); });
  const std::size_t copied = heap_bytes_of([] { return duplicated_culture(); });
  std::size_t geometry = 0;
  for (const auto& ref : culture.models) geometry += lib.get(ref.path)->geometry_bytes;
  std::printf("culture of the Shenyang centre tile (7.68 km, procedural): %zu instances of %zu models\n",
              culture.instances.size(), culture.models.size());
  std::printf("  shared geometry (one copy per model, a transform per instance): %zu KiB of heap (%zu KiB of vertex and index"
              " arrays in all)\n", shared / 1024, geometry / 1024);
  std::printf("  duplicated geometry (a copy per instance):                        %zu KiB of heap\n", copied / 1024);
  std::printf("  instancing saves %.1f%% (x%.1f less)\n\n", 100.0 * (1 - static_cast<double>(shared) / copied),
              static_cast<double>(copied) / shared);
}

// ---- timings ----

void BM_OptimiseKittyHawk(benchmark::State& state) {
  const pipeline::SourceModel source = pipeline::make_kitty_hawk();
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::optimise_model(source));
}
BENCHMARK(BM_OptimiseKittyHawk)->Unit(benchmark::kMillisecond)->Iterations(1);

void BM_BakeTexture(benchmark::State& state) {
  auto posts = st_helens_posts();
  if (!posts) return state.SkipWithError("SainteHelens.dem is absent");
  for (auto _ : state) benchmark::DoNotOptimize(pipeline::bake_terrain_colours(*posts, kTile, {}));
}
BENCHMARK(BM_BakeTexture)->Unit(benchmark::kMillisecond);

void BM_CompressTextureBc1WithMips(benchmark::State& state) {
  const auto& f = texture_figures();
  if (f.base.texels.empty()) return state.SkipWithError("SainteHelens.dem is absent");
  for (auto _ : state)
    benchmark::DoNotOptimize(pipeline::compress_tile_texture(f.base, kTile, formats::TextureOrigin::kBakedFromElevation));
}
BENCHMARK(BM_CompressTextureBc1WithMips)->Unit(benchmark::kMillisecond);

void BM_DecodeTexture(benchmark::State& state) {
  const auto& f = texture_figures();
  if (f.base.texels.empty()) return state.SkipWithError("SainteHelens.dem is absent");
  const auto section = formats::encode_texture_section(
      pipeline::compress_tile_texture(f.base, kTile, formats::TextureOrigin::kBakedFromElevation));
  const char* kinds[] = {"TEXR (BC1, ready to upload)", "PNG", "JPEG"};
  state.SetLabel(kinds[state.range(0)]);
  for (auto _ : state) {
    if (state.range(0) == 0) benchmark::DoNotOptimize(formats::decode_texture_section(section.bytes));
    if (state.range(0) == 1) benchmark::DoNotOptimize(decode_with("png", f.png));
    if (state.range(0) == 2) benchmark::DoNotOptimize(decode_with("jpg", f.jpeg));
  }
}
BENCHMARK(BM_DecodeTexture)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMicrosecond);

void BM_PlaceCityCulture(benchmark::State& state) {
  pipeline::CultureRules rules;
  rules.city = pipeline::CityCentre{"Shenyang", 0, 0};
  const pipeline::TileFootprint tile{-3840, -3840, 7680};
  pipeline::HeightGrid flat;
  flat.window = {-3870, -3870, 30, 259, 259};
  flat.heights_m.assign(259 * 259, 45.f);
  for (auto _ : state)
    benchmark::DoNotOptimize(pipeline::place_procedural_culture(flat, tile, rules, [](double, double) { return 45.0; }));
}
BENCHMARK(BM_PlaceCityCulture)->Unit(benchmark::kMillisecond);

void BM_BuildCultureNode(benchmark::State& state) {
  auto lib = library();
  for (auto _ : state) benchmark::DoNotOptimize(scene::build_culture_node(city_tile(), lib));
}
BENCHMARK(BM_BuildCultureNode)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  std::printf("=== model optimisation, each step measured (before -> after) ===\n");
  print_model_figures("Kitty Hawk 500, parametric", pipeline::make_kitty_hawk());
  print_model_figures("Kitty Hawk 500 imported from an OBJ triangle soup", obj_aircraft());
  std::printf("=== textures ===\n");
  print_texture_figures();
  std::printf("=== culture memory ===\n");
  print_culture_figures();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
