#pragma once
// k-way merge of several inputs by time. Stable: items with equal times come in
// input order, and each input's own order is kept. Nothing is copied: the item
// handed out borrows its source's bytes, and that source is advanced only at the
// next call (so the borrow stays valid as long as ItemSource promises).
#include <memory>
#include <vector>

#include "logcut/item.hpp"

namespace sslkit::logcut {

class Merger : public ItemSource {
 public:
  // The sources must outlive the merger. Items get `input` = their position.
  explicit Merger(std::vector<ItemSource*> sources);
  bool next(Item& out) override;

 private:
  struct Head {
    Item item;
    bool live = false;
  };
  std::vector<ItemSource*> sources_;
  std::vector<Head> heads_;
  std::vector<int> heap_;  // indices into heads_, min-heap by (t, input)
  bool primed_ = false;
  int refill_ = -1;        // the source whose head was handed out last: advance it first
  bool later(int a, int b) const;
  void sift_down(std::size_t i);
  void sift_up(std::size_t i);
};

}  // namespace sslkit::logcut
