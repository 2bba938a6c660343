#include "pipeline/distributed/mpi_cluster.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <climits>
#include <condition_variable>
#include <cstdlib>
#include <deque>
#include <limits>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace fvss::pipeline {
namespace {

constexpr int kRequestTag = 1;  // a rank's main thread asks rank 0 for the next item
constexpr int kReplyTag = 2;    // the item number, or kNoMoreItems
constexpr std::int64_t kNoMoreItems = -1;
// How often the dispatcher looks for requests while nothing else wakes it. A rank asks for its
// next item as soon as its worker takes the last one, so the wait is hidden behind that item
// (tiles and strips take milliseconds to seconds); polling faster only takes CPU from the
// workers (measured by make bench-mpi: 200 us cost a few per cent of the build).
constexpr auto kDispatchPoll = std::chrono::milliseconds(1);
// How often a rank looks for rank 0's reply. A blocking MPI_Recv would spin on a core the
// workers need (Open MPI busy-polls unless oversubscribed).
constexpr auto kReplyPoll = std::chrono::microseconds(100);

using Clock = std::chrono::steady_clock;

// Items handed to this rank and not yet taken by a worker.
class ItemQueue {
 public:
  // The next item, or kNoMoreItems once closed and empty; `waited_s` grows by the time waited.
  std::int64_t pop(double& waited_s) {
    std::unique_lock lock(mutex_);
    const auto start = Clock::now();
    changed_.wait(lock, [&] { return !items_.empty() || closed_; });
    waited_s += std::chrono::duration<double>(Clock::now() - start).count();
    if (items_.empty()) return kNoMoreItems;
    const std::int64_t i = items_.front();
    items_.pop_front();
    changed_.notify_all();  // the dispatcher refills
    return i;
  }
  void push(std::int64_t i) {
    std::lock_guard lock(mutex_);
    items_.push_back(i);
    changed_.notify_all();
  }
  void close() {
    std::lock_guard lock(mutex_);
    closed_ = true;
    changed_.notify_all();
  }
  void notify() { changed_.notify_all(); }
  bool needs_item() {
    std::lock_guard lock(mutex_);
    return !closed_ && items_.empty();
  }
  bool closed() {
    std::lock_guard lock(mutex_);
    return closed_;
  }
  template <class Duration>
  void wait_for(Duration d) {
    std::unique_lock lock(mutex_);
    changed_.wait_for(lock, d);
  }

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::int64_t> items_;
  bool closed_ = false;
};

// The lowest-numbered item of this rank that failed, and how.
struct LocalFailure {
  std::mutex mutex;
  std::int64_t item = std::numeric_limits<std::int64_t>::max();
  std::string message;
  void note(std::int64_t i, const std::string& why) {
    std::lock_guard lock(mutex);
    if (i < item) item = i, message = why;
  }
};

class MpiCluster final : public Cluster {
 public:
  MpiCluster(MPI_Comm comm, int rank, int ranks) : comm_(comm), rank_(rank), ranks_(ranks) {}
  ~MpiCluster() override {
    MPI_Comm_free(&comm_);
    MPI_Finalize();
  }
  int rank() const override { return rank_; }
  int ranks() const override { return ranks_; }

  Status run(WorkerPool& pool, std::int64_t count, const Item& item,
             const std::function<void(std::int64_t)>& on_done) override;

  void sum(std::span<double> v) override { reduce(v.data(), v.size(), MPI_DOUBLE, MPI_SUM); }
  void sum(std::span<std::uint64_t> v) override { reduce(v.data(), v.size(), MPI_UINT64_T, MPI_SUM); }
  void min(std::span<double> v) override { reduce(v.data(), v.size(), MPI_DOUBLE, MPI_MIN); }
  void max(std::span<double> v) override { reduce(v.data(), v.size(), MPI_DOUBLE, MPI_MAX); }
  void bitwise_or(std::span<std::uint8_t> v) override { reduce(v.data(), v.size(), MPI_UINT8_T, MPI_BOR); }

  Status agree(Status local) override {
    const int failing = agreed_lowest_rank(!local);
    if (failing == ranks_) return Ok{};
    return Error{named(failing, broadcast_from(failing, local ? std::string() : local.error()))};
  }
  std::string broadcast(const std::string& root_text) override { return broadcast_from(0, root_text); }
  std::vector<std::string> gather(const std::string& text) override;
  void barrier() override { MPI_Barrier(comm_); }

 private:
  // In place, in pieces an int count can hold.
  void reduce(void* data, std::size_t count, MPI_Datatype type, MPI_Op op) {
    int size = 0;
    MPI_Type_size(type, &size);
    auto* p = static_cast<char*>(data);
    while (count > 0) {
      const int n = static_cast<int>(std::min<std::size_t>(count, INT_MAX / 2));
      MPI_Allreduce(MPI_IN_PLACE, p, n, type, op, comm_);
      p += static_cast<std::size_t>(n) * static_cast<std::size_t>(size);
      count -= static_cast<std::size_t>(n);
    }
  }
  // The lowest rank for which `mine` holds, or ranks() when it holds for none.
  int agreed_lowest_rank(bool mine) {
    int candidate = mine ? rank_ : ranks_;
    MPI_Allreduce(MPI_IN_PLACE, &candidate, 1, MPI_INT, MPI_MIN, comm_);
    return candidate;
  }
  std::string broadcast_from(int root, const std::string& text) {
    long long length = static_cast<long long>(text.size());
    MPI_Bcast(&length, 1, MPI_LONG_LONG, root, comm_);
    std::string out = rank_ == root ? text : std::string(static_cast<std::size_t>(length), '\0');
    if (length > 0) MPI_Bcast(out.data(), static_cast<int>(length), MPI_CHAR, root, comm_);
    return out;
  }
  std::string named(int rank, const std::string& message) const {
    return ranks_ > 1 ? "rank " + std::to_string(rank) + ": " + message : message;
  }
  void dispatch(std::int64_t count, ItemQueue& queue, const std::atomic<bool>& pool_done,
                const std::atomic<std::int64_t>& completed, const std::atomic<bool>& failed,
                const std::function<void(std::int64_t)>& on_done);
  void request(ItemQueue& queue, const std::atomic<bool>& pool_done, const std::atomic<std::int64_t>& completed,
               const std::atomic<bool>& failed);

  MPI_Comm comm_;
  int rank_, ranks_;
};

// Rank 0's main thread: serves the other ranks' requests and keeps its own queue fed, until
// every item is out (or a failure stopped the job) and every rank has been told so.
void MpiCluster::dispatch(std::int64_t count, ItemQueue& queue, const std::atomic<bool>& pool_done,
                          const std::atomic<std::int64_t>& completed, const std::atomic<bool>& failed,
                          const std::function<void(std::int64_t)>& on_done) {
  std::int64_t next = 0, remote_done = 0, reported = -1;
  int told_to_stop = 0;
  bool stop = false;
  const auto hand_out = [&]() -> std::int64_t { return !stop && next < count ? next++ : kNoMoreItems; };
  for (;;) {
    int waiting = 0;
    MPI_Status probe{};
    while (MPI_Iprobe(MPI_ANY_SOURCE, kRequestTag, comm_, &waiting, &probe), waiting) {
      std::int64_t message[2];  // items finished since the last request, and whether one failed
      MPI_Recv(message, 2, MPI_INT64_T, probe.MPI_SOURCE, kRequestTag, comm_, MPI_STATUS_IGNORE);
      remote_done += message[0];
      if (message[1]) stop = true;
      const std::int64_t reply = hand_out();
      if (reply == kNoMoreItems) ++told_to_stop;
      MPI_Send(&reply, 1, MPI_INT64_T, probe.MPI_SOURCE, kReplyTag, comm_);
    }
    if (failed) stop = true;
    if (queue.needs_item()) {
      const std::int64_t mine = hand_out();
      if (mine == kNoMoreItems) queue.close();
      else queue.push(mine);
    }
    const std::int64_t done = completed + remote_done;
    if (on_done && done != reported) on_done(reported = done);
    if (pool_done && told_to_stop == ranks_ - 1) return;
    queue.wait_for(kDispatchPoll);
  }
}

// Another rank's main thread: asks rank 0 for an item whenever its queue is empty, telling it
// what finished and whether anything failed, until it hears there are no more.
void MpiCluster::request(ItemQueue& queue, const std::atomic<bool>& pool_done,
                         const std::atomic<std::int64_t>& completed, const std::atomic<bool>& failed) {
  std::int64_t reported = 0;
  for (;;) {
    // A failure is told at once (rank 0 then stops handing out work); a pool that stopped on one
    // still asks once: rank 0 counts every rank it has told.
    if (!queue.closed() && (queue.needs_item() || pool_done || failed)) {
      const std::int64_t done = completed;
      std::int64_t message[2] = {done - reported, failed ? 1 : 0};
      reported = done;
      std::int64_t item = kNoMoreItems;
      MPI_Request sent, received;
      MPI_Isend(message, 2, MPI_INT64_T, 0, kRequestTag, comm_, &sent);
      MPI_Irecv(&item, 1, MPI_INT64_T, 0, kReplyTag, comm_, &received);
      for (int replied = 0; MPI_Test(&received, &replied, MPI_STATUS_IGNORE), !replied;) std::this_thread::sleep_for(kReplyPoll);
      MPI_Wait(&sent, MPI_STATUS_IGNORE);
      if (item == kNoMoreItems) queue.close();
      else queue.push(item);
      continue;
    }
    if (pool_done && queue.closed()) return;
    queue.wait_for(std::chrono::milliseconds(1));
  }
}

Status MpiCluster::run(WorkerPool& pool, std::int64_t count, const Item& item,
                       const std::function<void(std::int64_t)>& on_done) {
  ItemQueue queue;
  std::atomic<bool> pool_done{false}, failed{false};
  std::atomic<std::int64_t> completed{0};
  LocalFailure failure;
  std::mutex figures_mutex;  // figures_ is the workers' until they are joined
  std::thread workers([&] {
    Status ignored = pool.run_pulled(
        [&]() -> std::int64_t {
          double waited = 0;
          const std::int64_t i = queue.pop(waited);
          std::lock_guard lock(figures_mutex);
          figures_.wait_seconds += waited;
          return i;
        },
        [&](std::int64_t i) -> Status {
          Status s = run_counted(item, i, figures_mutex);
          if (!s) {
            failure.note(i, s.error());
            failed = true;
          }
          ++completed;
          queue.notify();
          return s;
        });
    (void)ignored;  // the failure that counts is the lowest item's over all ranks, below
    pool_done = true;
    queue.notify();
  });
  if (rank_ == 0) dispatch(count, queue, pool_done, completed, failed, on_done);
  else request(queue, pool_done, completed, failed);
  workers.join();

  std::int64_t lowest = failure.item;
  MPI_Allreduce(MPI_IN_PLACE, &lowest, 1, MPI_INT64_T, MPI_MIN, comm_);
  if (lowest == std::numeric_limits<std::int64_t>::max()) return Ok{};
  const int owner = agreed_lowest_rank(failure.item == lowest);
  return Error{named(owner, broadcast_from(owner, failure.message))};
}

std::vector<std::string> MpiCluster::gather(const std::string& text) {
  int length = static_cast<int>(text.size());
  std::vector<int> lengths(rank_ == 0 ? static_cast<std::size_t>(ranks_) : 0);
  MPI_Gather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, 0, comm_);
  std::vector<int> offsets(lengths.size(), 0);
  for (std::size_t r = 1; r < lengths.size(); ++r) offsets[r] = offsets[r - 1] + lengths[r - 1];
  std::string all(lengths.empty() ? 0 : static_cast<std::size_t>(offsets.back() + lengths.back()), '\0');
  MPI_Gatherv(text.data(), length, MPI_CHAR, all.data(), lengths.data(), offsets.data(), MPI_CHAR, 0, comm_);
  std::vector<std::string> texts;
  for (std::size_t r = 0; r < lengths.size(); ++r)
    texts.push_back(all.substr(static_cast<std::size_t>(offsets[r]), static_cast<std::size_t>(lengths[r])));
  return texts;
}

bool set_in_environment(const char* name) {
  const char* value = std::getenv(name);
  return value && *value;
}

}  // namespace

bool launched_as_mpi_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (set_in_environment(name)) return true;
  return false;
}

Result<std::unique_ptr<Cluster>> join_mpi_job() {
  // Open MPI's memory patcher hooks every mmap/munmap to keep pinned-memory caches coherent: the
  // build's messages are a few bytes, so it pins nothing, but the hooks made its tiles' many
  // large allocations about 5 % slower (make bench-mpi, 8193^2). A user's own setting wins.
  setenv("OMPI_MCA_memory", "^patcher", 0);
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    return Error{"cannot join the MPI job (MPI_Init_thread failed)"};
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    return Error{"this MPI library cannot run threads beside MPI (MPI_THREAD_FUNNELED is not provided)"};
  }
  MPI_Comm comm;
  MPI_Comm_dup(MPI_COMM_WORLD, &comm);
  int rank = 0, ranks = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &ranks);
  auto cluster = std::make_unique<MpiCluster>(comm, rank, ranks);
  // srun without --mpi=pmix starts every task as its own one-rank job.
  if (const char* tasks = std::getenv("SLURM_NTASKS"); tasks && ranks == 1 && std::atoi(tasks) > 1)
    return Error{std::string("srun started ") + tasks +
                 " tasks but MPI sees one rank in each: run it as `srun --mpi=pmix` (or mpirun in the batch script)"};
  return std::unique_ptr<Cluster>(std::move(cluster));
}

Result<std::unique_ptr<Cluster>> join_build_cluster() {
  if (!launched_as_mpi_rank()) {
    // srun without a PMI plugin starts every task as a separate build of the same directory.
    if (const char* tasks = std::getenv("SLURM_STEP_NUM_TASKS"); tasks && std::atoi(tasks) > 1)
      return Error{std::string("srun started ") + tasks + " tasks without MPI: run it as `srun --mpi=pmix` (or mpirun)"};
    return single_process_cluster();
  }
  return join_mpi_job();
}

}  // namespace fvss::pipeline
