#include "pipeline/features/feature_groups.h"

#include <algorithm>
#include <atomic>
#include <map>
#include <numeric>
#include <thread>

namespace fvss::pipeline {

// A sweep along x keeping the boxes still in reach, joined by union-find.
std::vector<std::vector<int>> groups_of(const std::vector<FrameBox>& boxes, double margin) {
  const int n = static_cast<int>(boxes.size());
  auto box = [&](int a) -> const FrameBox& { return boxes[static_cast<std::size_t>(a)]; };
  std::vector<int> parent(static_cast<std::size_t>(n));
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](int a) {
    while (parent[static_cast<std::size_t>(a)] != a)
      a = parent[static_cast<std::size_t>(a)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
    return a;
  };
  auto empty = [&](int a) { return !(box(a).min_x_m <= box(a).max_x_m); };
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) { return box(a).min_x_m < box(b).min_x_m; });
  std::vector<int> active;
  for (int a : order) {
    if (empty(a)) continue;
    const FrameBox& x = box(a);
    std::erase_if(active, [&](int b) { return box(b).max_x_m + margin < x.min_x_m; });
    for (int b : active) {
      const FrameBox& y = box(b);
      if (y.min_y_m <= x.max_y_m + margin && x.min_y_m <= y.max_y_m + margin) parent[static_cast<std::size_t>(root(a))] = root(b);
    }
    active.push_back(a);
  }
  std::map<int, std::vector<int>> by_root;
  for (int a = 0; a < n; ++a)
    if (!empty(a)) by_root[root(a)].push_back(a);
  std::vector<std::vector<int>> out;
  for (auto& [r, members] : by_root) out.push_back(std::move(members));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.front() < b.front(); });
  return out;
}

void on_every_core(std::size_t count, const std::function<void(std::size_t)>& item) {
  std::atomic<std::size_t> next{0};
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < std::max(1u, std::thread::hardware_concurrency()); ++t)
    workers.emplace_back([&] {
      for (std::size_t i = next++; i < count; i = next++) item(i);
    });
  for (std::thread& w : workers) w.join();
}

}  // namespace fvss::pipeline
