#include "logcut/merge.hpp"

#include <utility>

namespace sslkit::logcut {

Merger::Merger(std::vector<ItemSource*> sources) : sources_(std::move(sources)), heads_(sources_.size()) {}

bool Merger::later(int a, int b) const {
  const auto ta = heads_[a].item.rec.t_ns, tb = heads_[b].item.rec.t_ns;
  return ta != tb ? ta > tb : a > b;
}

void Merger::sift_down(std::size_t i) {
  const std::size_t n = heap_.size();
  for (;;) {
    std::size_t l = 2 * i + 1, r = l + 1, m = i;
    if (l < n && later(heap_[m], heap_[l])) m = l;
    if (r < n && later(heap_[m], heap_[r])) m = r;
    if (m == i) return;
    std::swap(heap_[i], heap_[m]);
    i = m;
  }
}

void Merger::sift_up(std::size_t i) {
  while (i > 0) {
    std::size_t p = (i - 1) / 2;
    if (!later(heap_[p], heap_[i])) return;
    std::swap(heap_[p], heap_[i]);
    i = p;
  }
}

bool Merger::next(Item& out) {
  if (sources_.size() == 1) {  // the common case: no heap, no extra copy
    if (!sources_[0]->next(out)) return false;
    out.input = 0;
    return true;
  }
  if (!primed_) {
    primed_ = true;
    for (std::size_t i = 0; i < sources_.size(); ++i) {
      if (sources_[i]->next(heads_[i].item)) {
        heads_[i].item.input = static_cast<int>(i);
        heads_[i].live = true;
        heap_.push_back(static_cast<int>(i));
        sift_up(heap_.size() - 1);
      }
    }
  }
  if (refill_ >= 0) {
    const int i = refill_;
    refill_ = -1;
    if (sources_[i]->next(heads_[i].item)) {
      heads_[i].item.input = i;
      sift_down(0);
    } else {
      heads_[i].live = false;
      heap_[0] = heap_.back();
      heap_.pop_back();
      if (!heap_.empty()) sift_down(0);
    }
  }
  if (heap_.empty()) return false;
  const int i = heap_[0];
  const Item& head = heads_[i].item;
  out.rec.t_ns = head.rec.t_ns;
  out.rec.type = head.rec.type;
  out.rec.offset = head.rec.offset;
  out.input = i;
  out.seq = head.seq;
  out.env = head.env;
  out.borrow(head.payload());  // valid until the refill at the next call
  refill_ = i;
  return true;
}

}  // namespace sslkit::logcut
