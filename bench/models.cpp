#include "bench/models.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "engine/pipeline.hpp"
#include "runtime/generate.hpp"
#include "support/diagnostics.hpp"

namespace sinew::bench {

std::string_view to_string(Family f) {
  switch (f) {
    case Family::chain:
      return "chain";
    case Family::mesh:
      return "mesh";
    case Family::tree:
      return "tree";
  }
  return "?";
}

ir::Model generated(Family family, size_t nodes) {
  runtime::generate::Options options;
  options.prestretch = 0.01;
  switch (family) {
    case Family::chain:
      return runtime::generate::chain(nodes, options);
    case Family::mesh: {
      const auto side = static_cast<size_t>(std::lround(std::sqrt(static_cast<double>(nodes))));
      return runtime::generate::mesh(side, side, options);
    }
    case Family::tree: {
      const auto depth = static_cast<size_t>(std::lround(std::log2(static_cast<double>(nodes))));
      return runtime::generate::tree(std::max<size_t>(depth, 2), options);
    }
  }
  return {};
}

std::vector<Example> compiled_examples() {
  namespace fs = std::filesystem;
  const fs::path root = fs::path(SINEW_SOURCE_DIR) / "examples";
  std::vector<fs::path> files;
  if (fs::is_directory(root)) {
    for (const auto& entry : fs::recursive_directory_iterator(root))
      if (entry.is_regular_file() && entry.path().extension() == ".sinew")
        files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<Example> out;
  for (const fs::path& path : files) {
    engine::Session session;  // the one pipeline: compile and verify as `sinew run` does
    auto model = engine::compile_and_verify(path.string(), {}, session);
    if (!model) continue;
    out.push_back({fs::relative(path, root).string(), std::move(*model)});
  }
  return out;
}

std::string legacy_netlist(size_t bytes, size_t& statements) {
  // ~40 bytes a joint line, ~40 a tendon line, two tendons a joint: ~120 bytes per joint.
  const auto side = static_cast<size_t>(std::sqrt(static_cast<double>(bytes) / 120.0)) + 2;
  std::string text = "% generated legacy netlist\n";
  text.reserve(bytes + bytes / 8);
  statements = 0;
  for (size_t j = 0; j < side; ++j)
    for (size_t i = 0; i < side; ++i) {
      const bool border = i == 0 || j == 0 || i + 1 == side || j + 1 == side;
      text += fmt::format("J{}_{} = JOINT {:.2f} {:.2f} 0.00 0.50{}\n", i, j, 10.0 * double(i),
                          10.0 * double(j), border ? " /GROUNDED" : "");
      ++statements;
    }
  for (size_t j = 0; j < side; ++j)
    for (size_t i = 0; i < side; ++i) {
      if (i + 1 < side) {
        text +=
            fmt::format("H{}_{} = TENDON J{}_{} J{}_{} 9.90 1e+009 0.50\n", i, j, i, j, i + 1, j);
        ++statements;
      }
      if (j + 1 < side) {
        text +=
            fmt::format("V{}_{} = TENDON J{}_{} J{}_{} 9.90 1e+009 0.50\n", i, j, i, j, i, j + 1);
        ++statements;
      }
    }
  return text;
}

std::string loop_model(size_t elements) {
  return fmt::format(
      "% generated: a chain of {0} tendons written with loops\n"
      "param n = {0}\n"
      "let L = 10 mm\n"
      "J[0] = JOINT 0 0 0 0.5 /GROUNDED\n"
      "for i in 1..n - 1 {{\n"
      "  J[i] = JOINT (i * L) 0 0 0.5\n"
      "}}\n"
      "J[n] = JOINT (n * L) 0 0 0.5 /GROUNDED\n"
      "for i in 1..n {{\n"
      "  S[i] = TENDON J[i - 1] J[i] (0.99 * L) 1 GPa 0.5 mm\n"
      "}}\n",
      elements);
}

}  // namespace sinew::bench
