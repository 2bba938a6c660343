// Greedy insertion (Garland and Heckbert, "Fast Polygonal Approximation of Terrains and Height
// Fields", 1995): start from the tile's locked border polylines, then repeatedly insert the
// candidate sample farthest (vertically) from the Delaunay mesh until none is farther than
// the budget. Chosen over RTIN and meshoptimizer's edge collapse by measurement (the
// simplifier bench; table in tests/bench/simplifier_bench.cpp).
//
// Candidates are samples of one tile on its vertex lattice (plane.h): its posts at `stride`
// plus any scattered extra samples the caller adds (a coarse tile's per-cell extremes, the
// violators its exact measurement finds, the source samples between the posts). An extra that
// already is a vertex (two samples on one lattice point) is not a candidate of that triangle. Border samples are never
// candidates: the border is the caller's locked polyline. Vertex heights are quantised with
// `height_step_m` as they are inserted, so the errors seen here are those of the stored tile.
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

#include "pipeline/mesh/delaunay_tin.h"

namespace fvss::pipeline::mesh {

// A height at a point of the vertex lattice (plane.h): a post, or a source sample inserted at
// the lattice point nearest its own position, (u + du, v + dv), where its error is measured.
struct Sample {
  std::int32_t u = 0;
  std::int32_t v = 0;
  float z = 0;  // source height, metres
  float du = 0, dv = 0;  // lattice units, |du|, |dv| < 2; 0 for posts
};

// Locked border vertices along the 4 edges, each listing the chosen positions 0 < t < size
// (corners excluded) with their source heights: south (t = u, v = 0), east (u = size, t = v),
// north (t = u, v = size), west (u = 0, t = v).
struct BorderVertices {
  std::vector<Sample> south, east, north, west;
};

struct Candidates {
  std::int32_t size = 0;    // finest samples per tile side minus one
  std::int32_t stride = 1;  // post spacing in finest samples: a power of two, size % stride == 0
  std::vector<float> post_heights_m;  // (size / stride + 1)^2, row-major from the south
  float post(std::int32_t i, std::int32_t j) const {
    return post_heights_m[static_cast<std::size_t>(j) * static_cast<std::size_t>(size / stride + 1) +
                          static_cast<std::size_t>(i)];
  }
};

double quantise_height(double z_m, double step_m);

class GreedyMesher {
 public:
  GreedyMesher(Candidates candidates, const BorderVertices& border, double height_step_m);

  // Adds scattered candidates (border samples are ignored). Only the listed triangles are
  // scanned again: the caller names those that contain the new candidates (all when unsure).
  void add_extras(const std::vector<Sample>& extras, const std::vector<int>& containing);
  void add_extras(const std::vector<Sample>& extras);  // rescans every triangle
  // Inserts candidates until every candidate lies within budget_m of the mesh; returns the
  // number of vertices inserted.
  int refine(double budget_m);
  // Inserts one sample strictly inside the tile now, whatever its error; false when its lattice
  // point already is a vertex. For a source sample that is over budget at its own position while
  // its lattice point, in a neighbouring triangle, is not (an edge runs between the two).
  bool insert_now(const Sample& s);
  // Replaces the mesh by `tin`, a re-triangulation of it with more vertices and constrained
  // edges (conform_tin.h), and scans every triangle again; refine() then goes on from there.
  void replace_tin(DelaunayTin tin);
  const DelaunayTin& tin() const { return tin_; }
  const Candidates& candidates() const { return c_; }

  struct Worst {
    double error = -1;  // -1: the triangle holds no candidate
    Sample at;
  };
  // Triangle t's farthest candidate, from the plane arithmetic of plane.h (so the very error a
  // measurement of that sample gives), kept current as the mesh changes.
  const Worst& worst(int t) const { return worst_[static_cast<std::size_t>(t)]; }
  // Changes whenever triangle t is rescanned (its corners, or the candidates in it, changed).
  std::uint32_t version(int t) const { return stamp_[static_cast<std::size_t>(t)]; }

 private:
  struct QueueEntry {
    double error;
    int triangle;
    std::uint32_t stamp;
    bool operator<(const QueueEntry& o) const {
      return error != o.error ? error < o.error : triangle > o.triangle;  // deterministic ties
    }
  };
  Worst scan(int t) const;
  void rescan(const std::vector<int>& triangles);
  void rebuild_extra_index();
  double z_q(float z) const { return quantise_height(z, step_m_); }

  Candidates c_;
  double step_m_;
  DelaunayTin tin_;
  std::vector<Worst> worst_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t last_stamp_ = 0;  // stamps are never reused, so a replaced mesh's are all new
  std::priority_queue<QueueEntry> queue_;
  std::vector<Sample> extras_;            // grouped by cell, in the order they were added
  std::vector<std::uint32_t> cell_start_;  // extras of cell k: [cell_start_[k], cell_start_[k+1])
};

}  // namespace fvss::pipeline::mesh
