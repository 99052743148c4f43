/*
 * pcl_gamma - gamma-neighborhood graph constriction for the Point Cloud Library
 * SPDX-License-Identifier: BSD-3-Clause
 */
// The growth's queues must pop exactly what std::priority_queue
// pops: the results may not change with the container.
#include "quaternary_heap.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <queue>
#include <random>
#include <tuple>
#include <vector>

namespace
{

struct Item
{
  int key;
  std::uint32_t id; // ties of key broken by id: a total order
  bool
  operator<(const Item& o) const
  {
    return std::tie(key, id) < std::tie(o.key, o.id);
  }
};

/** The largest pops first: its bucket must come first. 2^8 buckets. */
struct ItemBucket
{
  int range;
  std::size_t
  operator()(const Item& x) const
  {
    return 255 - std::size_t(std::int64_t(x.key) * 256 / (std::int64_t(range) + 1));
  }
};

template <class Heap>
void
expectPopsWhatPriorityQueuePops(Heap make(int range))
{
  std::mt19937 rng(7);
  for (const int range : {3, 100, 1 << 30}) { // many ties of key, some, almost none
    std::uniform_int_distribution<int> key(0, range);
    std::uniform_int_distribution<int> action(0, 2);
    Heap heap = make(range);
    std::priority_queue<Item> reference;
    std::uint32_t next_id = 0;
    std::size_t popped = 0, mismatches = 0;
    for (int step = 0; step < 200000; ++step) {
      if (action(rng) > 0 || reference.empty()) { // pushes outnumber pops two to one
        const Item x{key(rng), next_id++};
        heap.push(x);
        reference.push(x);
        continue;
      }
      ASSERT_FALSE(heap.empty());
      const Item a = heap.top(), b = reference.top();
      mismatches += a.key != b.key || a.id != b.id;
      heap.pop();
      reference.pop();
      ++popped;
    }
    EXPECT_EQ(heap.size(), reference.size());
    while (!reference.empty()) {
      mismatches += heap.top().id != reference.top().id;
      heap.pop();
      reference.pop();
      ++popped;
    }
    EXPECT_TRUE(heap.empty());
    EXPECT_EQ(mismatches, 0u) << "range " << range << ", " << popped << " pops";
  }
}

TEST(QuaternaryHeap, PopsWhatPriorityQueuePops)
{
  expectPopsWhatPriorityQueuePops<pcl_gamma::detail::QuaternaryHeap<Item>>(
      [](int) { return pcl_gamma::detail::QuaternaryHeap<Item>(); });
}

TEST(BucketedHeap, PopsWhatPriorityQueuePops)
{
  using Heap = pcl_gamma::detail::BucketedHeap<Item, ItemBucket>;
  expectPopsWhatPriorityQueuePops<Heap>([](int range) { return Heap(8, ItemBucket{range}); });
}

} // namespace
