// Writes the fuzzers' seed corpora: valid tiles (golden, terrain, random, with extra sections)
// and manifests, so mutations start from files that reach deep into the decoders; and the
// project's own shipped definitions (data/): vehicles, check-case initial states, configurations
// and routes.
//   fvss_fuzz_seeds OUT   ->   OUT/tile-seeds/*.fvt, OUT/manifest-seeds/*.json, OUT/vehicle-seeds/...
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>

#include "formats/manifest_io.h"
#include "formats/model_codec.h"
#include "formats/tile_codec.h"
#include "tests/formats/manifest_fixtures.h"
#include "tests/formats/tile_fixtures.h"
#include "tests/formats/visual_fixtures.h"

namespace fs = std::filesystem;
using namespace fvss::formats;

namespace {

void write(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out << bytes;
}

void write(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  write(path, std::string(bytes.begin(), bytes.end()));
}

// Every .json file of `from`, copied into `to`.
void copy_json(const fs::path& from, const fs::path& to) {
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from))
    if (entry.path().extension() == ".json") fs::copy_file(entry.path(), to / entry.path().filename(), fs::copy_options::overwrite_existing);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fvss_fuzz_seeds OUT\n");
    return 2;
  }
  const fs::path out = argv[1];
  fs::create_directories(out / "tile-seeds");
  fs::create_directories(out / "manifest-seeds");
  fs::create_directories(out / "model-seeds");
  fs::create_directories(out / "visual_sections-seeds");
  write(out / "tile-seeds/golden.fvt", encode_tile(fvss::test::golden_tile()));
  write(out / "tile-seeds/terrain-17.fvt", encode_tile(fvss::test::terrain_tile(17, 60, 1)));
  write(out / "tile-seeds/terrain-33.fvt", encode_tile(fvss::test::terrain_tile(33, 300, 2)));
  Tile canonical = fvss::test::terrain_tile(33, 200, 3);
  canonicalise_triangle_rotation(canonical.mesh);
  write(out / "tile-seeds/terrain-33-canonical.fvt", encode_tile(canonical));
  std::mt19937 rng(1);
  for (int i = 0; i < 8; ++i) write(out / ("tile-seeds/random-" + std::to_string(i) + ".fvt"), encode_tile(fvss::test::random_tile(rng)));

  // Models, and texture (first byte even) and culture (odd) sections for fuzz_visual_sections.
  write(out / "model-seeds/golden.fvm", encode_model(fvss::test::golden_model()));
  auto section_seed = [&](const std::string& name, std::uint8_t selector, const std::vector<std::uint8_t>& bytes) {
    std::vector<std::uint8_t> seed{selector};
    seed.insert(seed.end(), bytes.begin(), bytes.end());
    write(out / ("visual_sections-seeds/" + name), seed);
  };
  section_seed("golden-texture", 0, encode_texture_section(fvss::test::golden_texture()).bytes);
  section_seed("golden-culture", 1, encode_culture_section(fvss::test::golden_culture()).bytes);
  std::mt19937 visual_rng(2);
  for (int i = 0; i < 4; ++i) {
    write(out / ("model-seeds/random-" + std::to_string(i) + ".fvm"), encode_model(fvss::test::random_model(visual_rng)));
    section_seed("texture-" + std::to_string(i), 0, encode_texture_section(fvss::test::random_texture(visual_rng)).bytes);
    section_seed("culture-" + std::to_string(i), 1, encode_culture_section(fvss::test::random_culture(visual_rng)).bytes);
  }

  Manifest manifest = fvss::test::sample_manifest();
  write(out / "manifest-seeds/sample.json", write_manifest_json(manifest));
  {  // a database built with features: the manifest's features record
    Manifest featured = manifest;
    featured.features = fvss::formats::FeatureRecord{"data/features/shenyang_zytx.geojson", std::string(64, 'a'), "EPSG:4326",
                                                     true, 42.9, 6, 60, 11403327, 18552, 11.5, 7.9, 81};
    write(out / "manifest-seeds/features.json", write_manifest_json(featured));
  }
  manifest.levels.clear();
  manifest.sources.clear();
  manifest.name.clear();
  write(out / "manifest-seeds/minimal.json", write_manifest_json(manifest));
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/aircraft", out / "vehicle-seeds");
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/checkcases", out / "initial_state-seeds");
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/configs", out / "app_config-seeds");
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/routes", out / "app_config-seeds");  // routes overlay a config
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/routes", out / "route-seeds");
  copy_json(fs::path(FVSS_SOURCE_DIR) / "data/routes/soak", out / "route-seeds");
  // Vector features: the shipped airfield, and one feature of every class near its origin.
  fs::create_directories(out / "features-seeds");
  fs::copy_file(fs::path(FVSS_SOURCE_DIR) / "data/features/shenyang_zytx.geojson", out / "features-seeds/shenyang_zytx.geojson",
                fs::copy_options::overwrite_existing);
  write(out / "features-seeds/classes.geojson", std::string(R"({"type": "FeatureCollection", "features": [
{"type": "Feature", "properties": {"fvss_class": "runway", "profile": [[123.47, 41.63, 52], [123.49, 41.64, 60]]},
 "geometry": {"type": "Polygon", "coordinates": [[[123.47, 41.63], [123.4705, 41.6296], [123.4905, 41.6396], [123.49, 41.64], [123.47, 41.63]]]}},
{"type": "Feature", "properties": {"fvss_class": "apron", "elevation_m": 55},
 "geometry": {"type": "Polygon", "coordinates": [[[123.475, 41.64], [123.48, 41.64], [123.48, 41.645], [123.475, 41.645], [123.475, 41.64]],
   [[123.476, 41.641], [123.477, 41.641], [123.477, 41.642], [123.476, 41.641]]]}},
{"type": "Feature", "properties": {"fvss_class": "water"},
 "geometry": {"type": "Polygon", "coordinates": [[[123.46, 41.62], [123.465, 41.62], [123.465, 41.625], [123.46, 41.62]]]}},
{"type": "Feature", "properties": {"fvss_class": "river", "width_m": 80},
 "geometry": {"type": "LineString", "coordinates": [[123.45, 41.61], [123.5, 41.66], [123.45, 41.66]]}},
{"type": "Feature", "properties": {"fvss_class": "shore"},
 "geometry": {"type": "LineString", "coordinates": [[123.44, 41.6], [123.52, 41.6]]}}]}
)"));
  // DAVE-ML: a small model of every construct, and NASA's models when ../shared is there.
  fs::create_directories(out / "daveml-seeds");
  write(out / "daveml-seeds/constructs.dml", std::string(R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML"><fileHeader name="seed"/>
<variableDef name="a" varID="a" units="deg" minValue="-30" maxValue="30"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<variableDef name="z" varID="z" units="nd"><calculation><math><apply><plus/><piecewise><piece><ci>y</ci>
<apply><lt/><ci>a</ci><cn>0</cn></apply></piece><otherwise><apply><abs/><ci>a</ci></apply></otherwise></piecewise>
<cn>1</cn></apply></math></calculation><isOutput/></variableDef>
<breakpointDef bpID="B"><bpVals>-10, 0, 10</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="a" extrapolate="both"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="B"/></breakpointRefs><dataTable>1 2 4</dataTable>
</griddedTableDef></functionDefn></function></DAVEfunc>
)"));
  // Splines on a gridded table, and an ungridded table of three variables on a grid.
  write(out / "daveml-seeds/splines.dml", std::string(R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML"><fileHeader name="seed"/>
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><isInput/></variableDef>
<variableDef name="c" varID="c" units="nd"><isInput/></variableDef>
<variableDef name="y" varID="y" units="nd"><isOutput/></variableDef>
<variableDef name="v" varID="v" units="nd"><isOutput/></variableDef>
<breakpointDef bpID="A"><bpVals>0 1 2 3</bpVals></breakpointDef>
<breakpointDef bpID="B"><bpVals>0 2</bpVals></breakpointDef>
<function name="f"><independentVarRef varID="a" interpolate="cubicSpline" extrapolate="both"/>
<independentVarRef varID="b" interpolate="quadraticSpline"/><dependentVarRef varID="y"/>
<functionDefn><griddedTableDef gtID="T"><breakpointRefs><bpRef bpID="A"/><bpRef bpID="B"/></breakpointRefs>
<dataTable>0 0, 0 1, 0 0, 0 0</dataTable></griddedTableDef></functionDefn></function>
<ungriddedTableDef utID="U"><dataPoint>0 0 0 1</dataPoint><dataPoint>1 0 0 2</dataPoint><dataPoint>0 1 0 3</dataPoint>
<dataPoint>1 1 0 4</dataPoint><dataPoint>0 0 1 5</dataPoint><dataPoint>1 0 1 6</dataPoint><dataPoint>0 1 1 7</dataPoint>
<dataPoint>1 1 1 8</dataPoint></ungriddedTableDef>
<function name="g"><independentVarRef varID="a"/><independentVarRef varID="b" interpolate="cubicSpline"/>
<independentVarRef varID="c"/><dependentVarRef varID="v"/><functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>
</DAVEfunc>
)"));
  // A scattered table of three variables (one point off the grid).
  write(out / "daveml-seeds/scattered3.dml", std::string(R"(<?xml version="1.0"?>
<DAVEfunc xmlns="http://daveml.org/2010/DAVEML"><fileHeader name="seed"/>
<variableDef name="a" varID="a" units="nd"><isInput/></variableDef>
<variableDef name="b" varID="b" units="nd"><isInput/></variableDef>
<variableDef name="c" varID="c" units="nd"><isInput/></variableDef>
<variableDef name="v" varID="v" units="nd"><isOutput/></variableDef>
<ungriddedTableDef utID="U"><dataPoint>0 0 0 1</dataPoint><dataPoint>1 0 0 2</dataPoint><dataPoint>0 1 0 3</dataPoint>
<dataPoint>1 1 0 4</dataPoint><dataPoint>0 0 1 5</dataPoint><dataPoint>1.2 0 1 6</dataPoint><dataPoint>0 1 1 7</dataPoint>
<dataPoint>1 1 1 8</dataPoint><dataPoint>0.5 0.5 0.5 9</dataPoint></ungriddedTableDef>
<function name="g"><independentVarRef varID="a"/><independentVarRef varID="b"/>
<independentVarRef varID="c"/><dependentVarRef varID="v"/><functionDefn><ungriddedTableRef utID="U"/></functionDefn></function>
</DAVEfunc>
)"));
  const fs::path models = fs::path(FVSS_SOURCE_DIR) / "../shared/data/checkcases/models";
  std::error_code ec;
  for (const auto& e : fs::recursive_directory_iterator(models, ec))
    if (e.path().extension() == ".dml") fs::copy_file(e.path(), out / "daveml-seeds" / e.path().filename(), fs::copy_options::overwrite_existing, ec);
  std::printf("fvss_fuzz_seeds: wrote seeds to %s\n", out.c_str());
  return 0;
}
