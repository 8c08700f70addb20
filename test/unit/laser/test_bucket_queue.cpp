#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "da_bsp_planner/core/laser/bucket_queue.h"

namespace da_bsp {
namespace {

struct Item {
  float bound;
  int id;
};

// What the global search relies on: items come out highest bound first to within a bucket's width (the
// oldest first among those of one bucket), bounds past the buckets come out last and in their exact
// order, and ceiling() never falls below a bound still queued (the search stops on it).
TEST(BucketQueue, HighestFirstToWithinAWidthFarBoundsExactlyAndTheCeilingAboveEveryItemLeft) {
  const double top = 10.0, width = 0.5;
  const std::size_t buckets = 8;  // bounds below 6 wait behind the buckets
  BucketQueue<Item> q(top, width, buckets);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> near(6.2f, 10.0f), far(-40.0f, 5.9f);
  std::vector<Item> queued;
  std::size_t pushed = 0;
  for (int k = 0; k < 400; ++k, ++pushed) {
    queued.push_back({k % 3 == 0 ? far(rng) : near(rng), k});
    q.push(queued.back());
  }
  std::vector<Item> out;
  while (!q.empty()) {
    const double ceiling = q.ceiling();
    for (const Item& i : queued) ASSERT_LE(i.bound, ceiling) << "item " << i.id << " above the ceiling";
    out.push_back(q.top());
    q.pop();
    queued.erase(std::find_if(queued.begin(), queued.end(), [&](const Item& i) { return i.id == out.back().id; }));
    // A child bounds no higher than its parent: the search pushes while it pops.
    if (out.size() % 5 == 0 && out.back().bound > 7.0f) {
      queued.push_back({out.back().bound - 0.3f, 1000 + static_cast<int>(out.size())});
      q.push(queued.back());
      ++pushed;
    }
  }
  ASSERT_EQ(out.size(), pushed);
  for (std::size_t k = 1; k < out.size(); ++k) {
    const Item &a = out[k - 1], &b = out[k];
    if (a.bound >= 6.0f)
      EXPECT_LT(b.bound, a.bound + width) << "items " << a.id << " then " << b.id;
    else
      EXPECT_LE(b.bound, a.bound) << "past the buckets, items " << a.id << " then " << b.id;
  }
  // The oldest first within a bucket: of two items of one bucket pushed before any pop, the first out
  // is the one pushed first.
  BucketQueue<Item> fifo(top, width, buckets);
  fifo.push({9.9f, 1});
  fifo.push({9.95f, 2});
  EXPECT_EQ(fifo.top().id, 1);
}

}  // namespace
}  // namespace da_bsp
