// The processes that run one build together: one (a plain `fvss-db build`) or the ranks of an
// MPI job (`mpirun -n N fvss-db build`, pipeline/distributed/mpi_cluster.h). The build is
// written once against this interface: which rank does an item never changes what the item
// writes, so the database is the same bytes for any number of ranks and threads.
//
// Every call is collective: all ranks make the same calls in the same order (the build's steps
// are deterministic, so they do; a step that can fail on one rank only, an I/O error, goes
// through agree() before the next collective call).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <span>
#include <string>
#include <vector>

#include "formats/result.h"
#include "pipeline/common/worker_pool.h"

namespace fvss::pipeline {

// What one rank did in the runs of a build: the build log's per-rank figures.
struct RankFigures {
  std::int64_t items = 0;       // work items run here
  double item_cpu_seconds = 0;  // CPU seconds of the threads running them
  double wait_seconds = 0;      // worker-seconds spent waiting for an item to be handed out
};

class Cluster {
 public:
  virtual ~Cluster() = default;
  virtual int rank() const = 0;
  virtual int ranks() const = 0;
  bool is_root() const { return rank() == 0; }

  // Runs item(i) for every i in [0, count) exactly once, on some rank's pool. Items go out one
  // at a time, in increasing order, to whichever worker of any rank asks next, so a faster or
  // less loaded rank takes more. Returns the same on every rank: Ok, or the failure of the
  // lowest-numbered item that failed (named with its rank when there are several); after a
  // failure no more items are handed out. `on_done` (root only, from any of its threads) hears
  // how many items the whole job has finished so far.
  using Item = std::function<Status(std::int64_t)>;
  virtual Status run(WorkerPool& pool, std::int64_t count, const Item& item,
                     const std::function<void(std::int64_t done)>& on_done = {}) = 0;

  // Element-wise over all ranks, the result on every rank.
  virtual void sum(std::span<double> values) = 0;
  virtual void sum(std::span<std::uint64_t> values) = 0;  // modulo 2^64
  virtual void min(std::span<double> values) = 0;
  virtual void max(std::span<double> values) = 0;
  virtual void bitwise_or(std::span<std::uint8_t> values) = 0;
  // Ok on every rank when every rank's `local` is Ok; otherwise the lowest failing rank's error
  // (named with its rank when there are several) on every rank.
  virtual Status agree(Status local) = 0;
  // The same for a step whose result is a value (opening a file, reading the sources).
  template <class T>
  Status agree_on(const Result<T>& local) {
    return agree(local ? Status(Ok{}) : Status(Error{local.error()}));
  }
  // The root's text on every rank.
  virtual std::string broadcast(const std::string& root_text) = 0;
  // Every rank's text, in rank order, on the root (empty elsewhere).
  virtual std::vector<std::string> gather(const std::string& text) = 0;
  virtual void barrier() = 0;

  // This rank's figures over every run() so far.
  const RankFigures& figures() const { return figures_; }

 protected:
  // item(i), its CPU seconds and count added to figures_ under `mutex`: what every run() records.
  Status run_counted(const Item& item, std::int64_t i, std::mutex& mutex);
  RankFigures figures_;
};

// A build in this process alone: run() is the pool's, the reductions are the identity.
std::unique_ptr<Cluster> single_process_cluster();

}  // namespace fvss::pipeline
