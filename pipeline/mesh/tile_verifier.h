// Exact vertical error of a tile's mesh against every finest sample it covers, touching only
// the samples that can matter. What the build records as a tile's error: the same maximum that
// measure_mesh_error (error_measure.h) finds by visiting every sample, bit for bit.
//
// Why it may skip samples: in a coarse post cell, a sample departs from the bilinear surface B
// of the cell's corner posts by at most the cell's deviation (above or below, measured when the
// tile's samples are streamed once, tile_inputs.h), and B - P for a mesh plane P is bilinear,
// so its extremes over the cell are at the corners. So |z - P| <= max(above + max_k(z_k - P_k),
// below + max_k(P_k - z_k)) over the cell's 4 corner posts k, a bound of a few operations per
// (triangle, cell) pair; the samples of a cell are read and measured only when the bound can
// exceed what is asked. Candidates (posts, extras) are measured by the simplifier already: its
// per-triangle worst (greedy_mesher.h) is an exact sample error too. Border samples are
// measured from the tile's border lines against the triangles along the border.
//
// Incremental: triangles are re-verified only when the simplifier changed them (version()), so
// the rounds after violators were inserted cost what the inserted vertices changed.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "formats/result.h"
#include "pipeline/mesh/error_measure.h"
#include "pipeline/mesh/greedy_mesher.h"
#include "pipeline/mesh/plane.h"
#include "pipeline/plan/sample_grid.h"

namespace fvss::pipeline::mesh {

// Per post cell of a coarse tile (cells x cells, row-major from the south): the largest
// (sample - B) and (B - sample) over the cell's samples strictly inside the tile, both >= 0.
// Cell (ci, cj) owns the samples ci s <= u < (ci + 1) s, cj s <= v < (cj + 1) s.
struct CellDeviations {
  std::int32_t stride = 1;
  std::int32_t cells = 0;  // 0: a finest tile, whose every sample is a candidate
  std::vector<double> above_m, below_m;
};

// Tile border samples at full resolution (size + 1 each): south and north west to east, west
// and east south to north.
struct BorderLines {
  std::span<const float> south_m, east_m, north_m, west_m;
};

struct Violation {
  int triangle = 0;
  Sample sample;  // the triangle's sample farthest from it, over the budget
};

class TileVerifier {
 public:
  // Verifies `mesher`'s mesh of the tile; everything given must outlive the verifier.
  TileVerifier(const SampleGrid& grid, const TileSamples& tile, const CellDeviations& cells, BorderLines borders,
               const GreedyMesher& mesher);

  // Checks the triangles the mesher changed since the last call against every sample they
  // cover: per triangle over budget, its farthest sample (deterministic: first found on ties).
  Result<std::vector<Violation>> violators(double budget_m);
  // After violators() found none: the exact maximum error over every sample of the tile.
  Result<double> max_error(double budget_m);

  std::uint64_t samples_measured() const { return samples_measured_; }

 private:
  struct Record {
    std::uint32_t version = 0;
    bool verified = false;
    double exact_m = -1;          // largest error measured in the triangle
    double skipped_bound_m = -1;  // largest bound of a cell left unmeasured in it
    Sample worst;
  };
  struct Run {  // samples u_lo..u_hi of one band's rows to measure against a triangle
    std::int32_t band, triangle, u_lo, u_hi;
  };
  template <class Keep>
  void collect_cells(int t, Keep&& keep, std::vector<Run>& runs);
  Status measure_runs(std::vector<Run>& runs);
  double border_error() const;
  double margin_m(const Plane& p) const;

  const SampleGrid& grid_;
  TileSamples tile_;
  const CellDeviations& cells_;
  BorderLines borders_;
  const GreedyMesher& mesher_;
  double height_scale_m_ = 0;  // bounds every |height| of the tile
  std::vector<Record> records_;
  std::vector<Plane> planes_;
  std::uint64_t samples_measured_ = 0;
};

}  // namespace fvss::pipeline::mesh
