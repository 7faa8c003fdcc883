#pragma once
// k-way merge of several inputs by time. Stable: items with equal times come in
// input order, and each input's own order is kept.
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
  bool later(int a, int b) const;
  void sift_down(std::size_t i);
  void sift_up(std::size_t i);
};

}  // namespace sslkit::logcut
