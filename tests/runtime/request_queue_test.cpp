// The request queue: needed now before predicted before background, the higher score first
// within an urgency; a request no longer wanted is cancelled before a worker sees it; a load in
// flight is not queued twice; an urgency beyond its dispatch limit waits; closing wakes workers.
#include <gtest/gtest.h>

#include <thread>

#include "runtime/paging/request_queue.h"

namespace {

using fvss::formats::TileKey;
using namespace fvss::paging;

TEST(RequestQueue, ServesByUrgencyThenScore) {
  RequestQueue queue;
  const std::vector<WantedLoad> wanted = {
      {{3, 0, 0}, Urgency::kBackground, 50}, {{3, 1, 0}, Urgency::kPredicted, 1},
      {{3, 2, 0}, Urgency::kNeededNow, 2},   {{3, 3, 0}, Urgency::kNeededNow, 9},
      {{3, 4, 0}, Urgency::kPredicted, 7},
  };
  const auto counts = queue.sync(wanted, 1.5);
  EXPECT_EQ(counts.issued, 5u);
  EXPECT_EQ(counts.cancelled, 0u);
  std::vector<TileKey> order;
  while (const auto r = queue.try_pop()) {
    order.push_back(r->key);
    EXPECT_EQ(r->issued_s, 1.5);
  }
  const std::vector<TileKey> expected = {{3, 3, 0}, {3, 2, 0}, {3, 4, 0}, {3, 1, 0}, {3, 0, 0}};
  EXPECT_EQ(order, expected);
  EXPECT_EQ(queue.in_flight(), 5u);
}

TEST(RequestQueue, StaleRequestsAreCancelledAndInFlightOnesNotRequeued) {
  RequestQueue queue;
  queue.sync(std::vector<WantedLoad>{{{2, 0, 0}}, {{2, 1, 0}}, {{2, 2, 0}}}, 0);
  const auto taken = queue.try_pop();
  ASSERT_TRUE(taken);
  // The view moved: only the taken tile and a new one are wanted now.
  const auto counts = queue.sync(std::vector<WantedLoad>{{taken->key}, {{2, 3, 3}}}, 1);
  EXPECT_EQ(counts.cancelled, 2u);
  EXPECT_EQ(counts.issued, 1u);
  EXPECT_EQ(queue.queued(Urgency::kNeededNow), 1u);
  EXPECT_TRUE(queue.holds(taken->key));
  queue.finish(taken->key);
  EXPECT_FALSE(queue.holds(taken->key));
  // Re-prioritising keeps the first request time (latency counts from the first request).
  queue.sync(std::vector<WantedLoad>{{{2, 3, 3}, Urgency::kPredicted, 4}}, 2);
  const auto r = queue.try_pop();
  ASSERT_TRUE(r);
  EXPECT_EQ(r->issued_s, 1);
  EXPECT_EQ(r->urgency, Urgency::kPredicted);
}

TEST(RequestQueue, DispatchLimitsHoldRequestsBackAndClosingWakesWorkers) {
  RequestQueue queue;
  queue.set_dispatch_limit(Urgency::kBackground, 0);
  queue.set_dispatch_limit(Urgency::kPredicted, 1);
  queue.sync(std::vector<WantedLoad>{{{1, 0, 0}, Urgency::kBackground, 1}, {{1, 1, 0}, Urgency::kPredicted, 1},
                                     {{1, 1, 1}, Urgency::kPredicted, 0.5}}, 0);
  EXPECT_EQ(queue.try_pop()->key, (TileKey{1, 1, 0}));
  EXPECT_FALSE(queue.try_pop().has_value()) << "one predicted load allowed, no background";
  queue.set_dispatch_limit(Urgency::kBackground, 1);
  EXPECT_EQ(queue.try_pop()->key, (TileKey{1, 0, 0}));
  EXPECT_FALSE(queue.try_pop().has_value());
  // A more urgent load uses up the room of the less urgent ones.
  queue.sync(std::vector<WantedLoad>{{{4, 0, 0}, Urgency::kNeededNow, 1}, {{4, 1, 0}, Urgency::kBackground, 1}}, 0);
  queue.set_dispatch_limit(Urgency::kNeededNow, 5);
  queue.set_dispatch_limit(Urgency::kBackground, 1);
  EXPECT_EQ(queue.try_pop()->key, (TileKey{4, 0, 0}));
  EXPECT_FALSE(queue.try_pop().has_value());
  std::thread worker([&] { EXPECT_FALSE(queue.pop_wait().has_value()); });
  queue.close();
  worker.join();
}

}  // namespace
