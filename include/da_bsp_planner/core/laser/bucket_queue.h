// The global search's open nodes, highest bound first to within a bucket's width: the nodes wait in
// buckets of `width` below the first bound, the oldest first within one. A node's children never bound
// higher than it, so the front only moves down, and a push or a pop costs O(1) where a binary heap of
// a real scan's few hundred thousand open nodes missed the cache at every level of each pop. Bounds
// more than `buckets` widths down wait in a heap behind the buckets, in their exact order.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace da_bsp {

// T has a `bound` (float or double).
template <class T>
class BucketQueue {
 public:
  BucketQueue(double top, double width, std::size_t buckets) : top_(top), width_(width), max_buckets_(buckets) {}
  bool empty() const { return front_ >= buckets_.size() && rest_.empty(); }
  // The next out; the queue must not be empty.
  const T& top() const { return front_ < buckets_.size() ? buckets_[front_].items[buckets_[front_].head] : rest_.front(); }
  // No item left has a bound above this.
  double ceiling() const {
    return front_ < buckets_.size() ? top_ - static_cast<double>(front_) * width_ + 1e-9
                                    : static_cast<double>(rest_.front().bound);
  }
  void push(const T& item) {
    const double b = (top_ - static_cast<double>(item.bound)) / width_;
    if (!(b < static_cast<double>(max_buckets_))) {
      rest_.push_back(item);
      std::push_heap(rest_.begin(), rest_.end(), lower);
      return;
    }
    const std::size_t k = b > 0.0 ? static_cast<std::size_t>(b) : 0;
    if (k >= buckets_.size()) buckets_.resize(k + 1);
    buckets_[k].items.push_back(item);
    front_ = std::min(front_, k);
  }
  void pop() {
    if (front_ >= buckets_.size()) {
      std::pop_heap(rest_.begin(), rest_.end(), lower);
      rest_.pop_back();
      return;
    }
    Bucket& b = buckets_[front_];
    if (++b.head < b.items.size()) return;
    b = Bucket();
    while (front_ < buckets_.size() && buckets_[front_].items.empty()) ++front_;
  }

 private:
  struct Bucket {
    std::vector<T> items;
    std::size_t head = 0;  // the next out
  };
  static bool lower(const T& a, const T& b) { return a.bound < b.bound; }
  double top_, width_;
  std::size_t max_buckets_;
  std::vector<Bucket> buckets_;
  std::size_t front_ = std::numeric_limits<std::size_t>::max();  // the first bucket not empty
  std::vector<T> rest_;
};

}  // namespace da_bsp
