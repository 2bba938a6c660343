#include "pipeline/common/cluster.h"

#include <atomic>
#include <mutex>

namespace fvss::pipeline {
namespace {

class SingleProcess final : public Cluster {
 public:
  int rank() const override { return 0; }
  int ranks() const override { return 1; }

  Status run(WorkerPool& pool, std::int64_t count, const Item& item,
             const std::function<void(std::int64_t)>& on_done) override {
    std::atomic<std::int64_t> next{0}, done{0};
    std::mutex figures_mutex;
    Status status = pool.run_pulled(
        [&]() -> std::int64_t {
          const std::int64_t i = next.fetch_add(1);
          return i < count ? i : -1;
        },
        [&](std::int64_t i) -> Status {
          Status s = run_counted(item, i, figures_mutex);
          if (on_done) on_done(++done);
          return s;
        });
    return status;
  }

  void sum(std::span<double>) override {}
  void sum(std::span<std::uint64_t>) override {}
  void min(std::span<double>) override {}
  void max(std::span<double>) override {}
  void bitwise_or(std::span<std::uint8_t>) override {}
  Status agree(Status local) override { return local; }
  std::string broadcast(const std::string& root_text) override { return root_text; }
  std::vector<std::string> gather(const std::string& text) override { return {text}; }
  void barrier() override {}
};

}  // namespace

Status Cluster::run_counted(const Item& item, std::int64_t i, std::mutex& mutex) {
  const double start = thread_cpu_seconds();
  Status s = item(i);
  const double cpu = thread_cpu_seconds() - start;
  std::lock_guard lock(mutex);
  ++figures_.items;
  figures_.item_cpu_seconds += cpu;
  return s;
}

std::unique_ptr<Cluster> single_process_cluster() { return std::make_unique<SingleProcess>(); }

}  // namespace fvss::pipeline
