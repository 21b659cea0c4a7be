// Provenance frames as a shared chain of immutable links, innermost first. Every entity made
// inside one instance or loop iteration shares that context's link, and nested contexts share
// their outer links: a deep submodel tree stores one frame per instance instead of a copy of
// the whole chain (with its strings) per entity, which was most of the memory of elaborating
// a tree of 2^20 leaves (issue 14).
#pragma once
#include <cstddef>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

#include "support/source.hpp"

namespace sinew::ir {

/// How an entity was reached, e.g. {"in instance `ulnar` (mirror of `radial`)", span of the
/// instantiation}, {"in loop `i = 3`", span of the loop}.
struct Frame {
  std::string what;
  support::Span span;
};

class Frames {
  struct Link {
    Frame frame;
    std::shared_ptr<const Link> outer;
    size_t size = 1;  ///< links from this one outwards
  };

 public:
  /// Walks from the innermost frame outwards.
  class iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = Frame;
    using difference_type = std::ptrdiff_t;
    using pointer = const Frame*;
    using reference = const Frame&;
    iterator() = default;
    explicit iterator(const Link* at) : at_(at) {}
    reference operator*() const { return at_->frame; }
    pointer operator->() const { return &at_->frame; }
    iterator& operator++() {
      at_ = at_->outer.get();
      return *this;
    }
    iterator operator++(int) {
      iterator old = *this;
      ++*this;
      return old;
    }
    friend bool operator==(iterator, iterator) = default;

   private:
    const Link* at_ = nullptr;
  };

  iterator begin() const { return iterator(inner_.get()); }
  iterator end() const { return iterator(); }
  size_t size() const { return inner_ ? inner_->size : 0; }
  bool empty() const { return !inner_; }
  const Frame& front() const { return at(0); }          ///< the innermost
  const Frame& back() const { return at(size() - 1); }  ///< the outermost
  /// The frame `i` links out from the innermost; throws std::out_of_range past the end.
  const Frame& at(size_t i) const;
  /// These frames inside `frame`: `frame` becomes the innermost, the rest is shared.
  Frames within(Frame frame) const;
  /// Without the innermost frame (shared).
  Frames outer() const;
  /// Appends `frame` as the outermost: copies the links (a mirror's image of an entity).
  void push_back(Frame frame);
  std::vector<Frame> outermost_first() const;
  /// The same links (a cache key: entities of one context share it).
  const void* identity() const { return inner_.get(); }
  /// Heap bytes one link holding `frame` takes (the control block, the link and the text).
  static size_t link_bytes(const Frame& frame);

 private:
  std::shared_ptr<const Link> inner_;
};

}  // namespace sinew::ir
