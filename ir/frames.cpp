// The shared provenance chain (see frames.hpp).
#include "ir/frames.hpp"

#include <stdexcept>

#include "ir/heap.hpp"

namespace sinew::ir {

const Frame& Frames::at(size_t i) const {
  if (i >= size()) throw std::out_of_range("Frames::at");
  const Link* link = inner_.get();
  for (; i > 0; --i) link = link->outer.get();
  return link->frame;
}

Frames Frames::within(Frame frame) const {
  Frames f;
  f.inner_ = std::make_shared<const Link>(Link{std::move(frame), inner_, size() + 1});
  return f;
}

Frames Frames::outer() const {
  Frames f;
  if (inner_) f.inner_ = inner_->outer;
  return f;
}

void Frames::push_back(Frame frame) {
  Frames rebuilt = Frames().within(std::move(frame));
  std::vector<Frame> old = outermost_first();
  for (Frame& f : old) rebuilt = rebuilt.within(std::move(f));
  *this = std::move(rebuilt);
}

std::vector<Frame> Frames::outermost_first() const {
  std::vector<Frame> out(size());
  size_t i = out.size();
  for (const Frame& f : *this) out[--i] = f;
  return out;
}

size_t Frames::link_bytes(const Frame& frame) {
  // make_shared puts the reference counts and the link in one allocation.
  constexpr size_t kControl = 16;
  return heap_chunk(kControl + sizeof(Link)) + string_heap(frame.what);
}

}  // namespace sinew::ir
