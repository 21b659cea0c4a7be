// The IR's canonical text form (`sinew ir`): one entity per line, sorted by id, names beside
// ids, doubles in fmt's shortest round-trip form. Stable and diffable: golden tests compare it.
#pragma once
#include <string>

#include "ir/model.hpp"
#include "support/source.hpp"

namespace sinew::ir {

/// Prints every field of `model`; a field left at its default for the entity's kind (a zero
/// axis on a free node, no contacts, ...) is omitted, so the text is lossless but short.
/// `with_locations` adds each entity's provenance (`@ file:line:col` and its frames); with
/// `sources` null, spans are printed as byte ranges.
std::string print(const Model& model, bool with_locations,
                  const support::SourceManager* sources = nullptr);

}  // namespace sinew::ir
