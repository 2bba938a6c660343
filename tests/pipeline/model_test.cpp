// The default Kitty Hawk 500 and the model optimiser: the aircraft has the definition's size and
// every moving part the runtime drives; every optimisation step keeps the model drawable and
// does what it says; the level-of-detail chain keeps the error bound it records (checked here
// by an independent sampler); and the model file round-trips.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

#include "formats/model_codec.h"
#include "pipeline/model/kitty_hawk.h"
#include "pipeline/model/kitty_hawk_parts.h"
#include "pipeline/model/mesh_cleanup.h"
#include "pipeline/model/model_optimiser.h"
#include "pipeline/model/node_transforms.h"

using namespace fvss;
using formats::PartChannel;

namespace {

const pipeline::OptimisedModel& optimised_aircraft() {
  static const pipeline::OptimisedModel model = [] {
    auto made = pipeline::optimise_model(pipeline::make_kitty_hawk());
    EXPECT_TRUE(made.ok()) << made.error();
    return std::move(*made);
  }();
  return model;
}

using P = std::array<double, 3>;

P sub(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const P& a, const P& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Brute-force distance from p to triangle abc: the plane's foot when it falls inside (tested
// by barycentric signs), else the nearest of the three edges. Written apart from the
// pipeline's grid-accelerated Ericson code on purpose.
double segment_distance(const P& p, const P& a, const P& b) {
  const P ab = sub(b, a);
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(sub(p, a), ab) / len2, 0.0, 1.0) : 0.0;
  const P q{a[0] + t * ab[0], a[1] + t * ab[1], a[2] + t * ab[2]};
  return std::sqrt(dot(sub(p, q), sub(p, q)));
}

double triangle_distance(const P& p, const P& a, const P& b, const P& c) {
  const P u = sub(b, a), v = sub(c, a);
  const P n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double n2 = dot(n, n);
  if (n2 > 1e-24) {
    const double d = dot(sub(p, a), n) / n2;
    const P f{p[0] - d * n[0], p[1] - d * n[1], p[2] - d * n[2]};
    auto side = [&](const P& x, const P& y) {
      const P e = sub(y, x), w = sub(f, x);
      return dot({e[1] * w[2] - e[2] * w[1], e[2] * w[0] - e[0] * w[2], e[0] * w[1] - e[1] * w[0]}, n);
    };
    if (side(a, b) >= 0 && side(b, c) >= 0 && side(c, a) >= 0) return std::abs(d) * std::sqrt(n2);
  }
  return std::min({segment_distance(p, a, b), segment_distance(p, b, c), segment_distance(p, c, a)});
}

struct Soup {
  std::vector<std::array<P, 3>> triangles;
};

Soup soup_of(const formats::ModelMesh& mesh) {
  Soup s;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    std::array<P, 3> tri;
    for (int k = 0; k < 3; ++k) {
      const auto q = formats::vertex_position(mesh, mesh.vertices[mesh.indices[t + k]]);
      tri[k] = {q[0], q[1], q[2]};
    }
    s.triangles.push_back(tri);
  }
  return s;
}

double distance_to(const P& p, const Soup& s) {
  double best = 1e300;
  for (const auto& t : s.triangles) best = std::min(best, triangle_distance(p, t[0], t[1], t[2]));
  return best;
}

// The largest distance found from random points of `from` (corners, centroids and 12 random
// points a triangle) to `to`.
double sampled_deviation(const Soup& from, const Soup& to, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  double worst = 0;
  for (const auto& t : from.triangles) {
    std::vector<std::array<double, 2>> weights = {{0, 0}, {1, 0}, {0, 1}, {1 / 3.0, 1 / 3.0}};
    for (int k = 0; k < 12; ++k) {
      double a = unit(rng), b = unit(rng);
      if (a + b > 1) a = 1 - a, b = 1 - b;
      weights.push_back({a, b});
    }
    for (const auto& [a, b] : weights) {
      const P p{t[0][0] + a * (t[1][0] - t[0][0]) + b * (t[2][0] - t[0][0]),
                t[0][1] + a * (t[1][1] - t[0][1]) + b * (t[2][1] - t[0][1]),
                t[0][2] + a * (t[1][2] - t[0][2]) + b * (t[2][2] - t[0][2])};
      worst = std::max(worst, distance_to(p, to));
    }
  }
  return worst;
}

}  // namespace

TEST(KittyHawk, HasTheDefinitionsSpanAndLength) {
  const pipeline::SourceModel model = pipeline::make_kitty_hawk();
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9, min_z = 1e9, max_z = -1e9;
  for (const auto& mesh : model.meshes)
    for (const auto& v : mesh.vertices) {
      min_x = std::min<double>(min_x, v.position[0]), max_x = std::max<double>(max_x, v.position[0]);
      min_y = std::min<double>(min_y, v.position[1]), max_y = std::max<double>(max_y, v.position[1]);
      min_z = std::min<double>(min_z, v.position[2]), max_z = std::max<double>(max_z, v.position[2]);
    }
  // Span and length of the definition (FLIGHT-DATA.md: 10 m; LE-500 7.743 m): to the centimetre
  // of the airfoil's rounded tip and the spinner's tip.
  EXPECT_NEAR(max_y - min_y, 10.0, 0.02);
  EXPECT_NEAR(max_x - min_x, 7.743, 0.03);
  EXPECT_NEAR(max_z - min_z, 3.2, 0.3) << "gear down to the fin's top";
  EXPECT_NEAR(min_z, pipeline::kitty_hawk::kGroundZ_m, 0.01) << "the wheels stand on the ground line";
}

TEST(KittyHawk, HasEveryMovingPartTheRuntimeDrives) {
  const pipeline::SourceModel model = pipeline::make_kitty_hawk();
  std::map<std::string, const pipeline::SourceNode*> nodes;
  for (const auto& node : model.nodes) nodes[node.name] = &node;
  const std::map<std::string, PartChannel> parts = {
      {"propeller", PartChannel::kPropeller}, {"gear_nose", PartChannel::kGear}, {"gear_left", PartChannel::kGear},
      {"gear_right", PartChannel::kGear},     {"door", PartChannel::kDoor},      {"aileron_left", PartChannel::kAileron},
      {"aileron_right", PartChannel::kAileron}, {"elevator", PartChannel::kElevator},
      {"rudder", PartChannel::kRudder},       {"flap_left", PartChannel::kFlaps}, {"flap_right", PartChannel::kFlaps}};
  for (const auto& [name, channel] : parts) {
    ASSERT_TRUE(nodes.count(name)) << name;
    EXPECT_EQ(nodes[name]->motion.channel, channel) << name;
    EXPECT_FALSE(nodes[name]->meshes.empty()) << name << " has geometry";
  }
  for (const char* name : {"airframe", "canopy", "wing", "tail", "wheel_nose", "wheel_left", "wheel_right"})
    EXPECT_TRUE(nodes.count(name)) << name;
  // Wheels ride on their legs.
  EXPECT_EQ(model.nodes[static_cast<std::size_t>(nodes["wheel_left"]->parent)].name, "gear_left");
  EXPECT_EQ(nodes["gear_nose"]->motion.channel_index, 0);
  EXPECT_EQ(nodes["gear_left"]->motion.channel_index, 1);
  EXPECT_EQ(nodes["gear_right"]->motion.channel_index, 2);
  // Ailerons move opposite each other for one channel value; flaps together.
  EXPECT_EQ(nodes["aileron_left"]->motion.gain, -nodes["aileron_right"]->motion.gain);
  EXPECT_EQ(nodes["flap_left"]->motion.gain, nodes["flap_right"]->motion.gain);
  // The gear is modelled down: extension 1 is no motion, 0 the folded angle.
  const auto& nose = nodes["gear_nose"]->motion;
  EXPECT_NEAR(nose.offset + nose.gain * 1.0, 0.0, 1e-6);
  EXPECT_GT(std::abs(nose.offset), 1.4);
}

TEST(ModelOptimiser, EveryStepKeepsOrImprovesWhatItMeasures) {
  const auto& optimised = optimised_aircraft();
  ASSERT_EQ(optimised.steps.size(), 6u);
  for (const auto& step : optimised.steps) {
    EXPECT_LE(step.after.triangles, step.before.triangles) << step.name;
    EXPECT_LE(step.after.vertices, step.before.vertices) << step.name;
    EXPECT_LE(step.after.draw_calls, step.before.draw_calls) << step.name;
  }
  const auto& merge = optimised.steps[0];
  EXPECT_LT(merge.after.draw_calls, merge.before.draw_calls) << "meshes of one material in a node are one draw";
  const auto& cache = optimised.steps[3];
  EXPECT_LT(cache.after.acmr, cache.before.acmr * 0.9) << "vertex cache order saves at least 10% of transforms";
  const auto& overdraw = optimised.steps[4];
  EXPECT_LT(overdraw.after.overdraw, overdraw.before.overdraw) << "overdraw order lowers overdraw";
  EXPECT_LT(overdraw.after.acmr, cache.before.acmr) << "and keeps most of the cache gain (threshold 1.05)";
  const auto& fetch = optimised.steps[5];
  // Dropping unused vertices shrinks the buffer the ratio divides by: equal to 0.1%.
  EXPECT_LE(fetch.after.overfetch, fetch.before.overfetch + 1e-3);
  EXPECT_LT(optimised.file_bytes, optimised.source_bytes / 4) << "quantised, meshopt-coded and zstd'd";
}

TEST(ModelOptimiser, DegenerateAndRepeatedTrianglesAreRemovedAndTwoSidedOnesKept) {
  formats::ModelMesh mesh;
  mesh.position_step_m = {0.001f, 0.001f, 0.001f};
  mesh.vertices = {{{0, 0, 0}, {}, {}}, {{1000, 0, 0}, {}, {}}, {{0, 1000, 0}, {}, {}}, {{2000, 0, 0}, {}, {}}};
  mesh.indices = {0, 1, 2,  1, 2, 0,  /* the same, rotated */ 0, 2, 1, /* reverse: two-sided, kept */
                  0, 0, 2,  /* repeated corner */ 0, 1, 3 /* collinear */};
  pipeline::remove_degenerate_and_redundant_triangles(mesh);
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 1}));
}

TEST(ModelOptimiser, DuplicateVerticesAtTheStoredPrecisionMerge) {
  pipeline::SourceMesh source;
  // Two triangles sharing an edge, each with its own copies of the shared corners (a soup).
  source.vertices = {{{0, 0, 0}, {0, 0, 1}, {0, 0}}, {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}},
                     {{1, 0, 0}, {0, 0, 1}, {1, 0}}, {{1, 1, 0}, {0, 0, 1}, {1, 1}}, {{0, 1, 0}, {0, 0, 1}, {0, 1}}};
  source.indices = {0, 1, 2, 3, 4, 5};
  formats::ModelMesh mesh = pipeline::quantise_mesh(source);
  pipeline::merge_duplicate_vertices(mesh);
  EXPECT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.indices.size(), 6u);
}

TEST(LodChain, HasCoarserLevelsWithIncreasingSwitchDistances) {
  const auto& optimised = optimised_aircraft();
  const auto& model = optimised.model;
  ASSERT_GE(model.lods.size(), 2u);
  for (std::size_t l = 1; l < optimised.lods.size(); ++l) {
    EXPECT_LT(optimised.lods[l].triangles, optimised.lods[l - 1].triangles * 0.8);
    EXPECT_GT(model.lods[l].switch_out_m, model.lods[l - 1].switch_out_m);
    EXPECT_GT(model.lods[l].error_m, model.lods[l - 1].error_m);
  }
  // Level 1 starts where its error is one pixel of a 1080-line, 60-degree display.
  const double pixels_per_radian = 1080 / (2 * std::tan(M_PI / 6));
  EXPECT_NEAR(model.lods[0].switch_out_m, model.lods[1].error_m * pixels_per_radian, 1.0);
}

TEST(LodChain, KeepsTheErrorBoundItRecords) {
  const auto& model = optimised_aircraft().model;
  std::mt19937 rng(42);
  for (std::size_t l = 1; l < model.lods.size(); ++l) {
    double worst = 0;
    for (const auto& node : model.nodes)
      for (std::size_t i = 0; i < node.lod_meshes[0].size(); ++i) {
        const std::uint32_t full = node.lod_meshes[0][i], coarse = node.lod_meshes[l][i];
        if (full == coarse) continue;
        const Soup a = soup_of(model.meshes[full]), b = soup_of(model.meshes[coarse]);
        worst = std::max({worst, sampled_deviation(a, b, rng), sampled_deviation(b, a, rng)});
      }
    // The recorded error is a proven bound (mesh_distance.h): no sample may exceed it, beyond
    // float rounding of positions of a 10 m model (1e-5 m).
    EXPECT_LE(worst, model.lods[l].error_m + 1e-5) << "level " << l;
    // And it is a useful bound, not a wild one: within the sampler's reach plus a tenth of the
    // level's target (kTolerancePerTarget) and a margin for what 12 random points miss.
    EXPECT_GT(worst, 0.5 * model.lods[l].error_m) << "level " << l;
  }
}

TEST(ModelFile, TheOptimisedAircraftRoundTrips) {
  const auto& model = optimised_aircraft().model;
  ASSERT_TRUE(formats::check_model(model).ok()) << formats::check_model(model).error();
  const auto bytes = formats::encode_model(model);
  const auto decoded = formats::decode_model(bytes);
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  EXPECT_EQ(*decoded, model);
  const auto again = pipeline::optimise_model(pipeline::make_kitty_hawk());
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(formats::encode_model(again->model), bytes) << "deterministic";
}

TEST(ModelOptimiser, UnmeasuredStepsMakeTheSameModel) {
  // The database build skips the step measurements (no report): the file must not change.
  pipeline::OptimiseOptions quiet;
  quiet.measure_steps = false;
  const auto unmeasured = pipeline::optimise_model(pipeline::make_kitty_hawk(), quiet);
  ASSERT_TRUE(unmeasured.ok()) << unmeasured.error();
  EXPECT_TRUE(unmeasured->steps.empty());
  EXPECT_EQ(formats::encode_model(unmeasured->model), formats::encode_model(optimised_aircraft().model));
}
