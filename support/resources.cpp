// resource_candidates / resource_dir (resources.hpp). Nothing is cached but the location of
// this object: SINEW_PATH is read at every call, so a test or host may change it.
#include "support/resources.hpp"

#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>
#include <system_error>

#ifndef SINEW_SOURCE_DIR
#define SINEW_SOURCE_DIR ""
#endif
#ifndef SINEW_BUILD_DIR
#define SINEW_BUILD_DIR ""
#endif

namespace sinew::support {
namespace fs = std::filesystem;
namespace {

// An address inside this object (libsinew.so, or the executable support is linked into).
void anchor() {}

fs::path canonical_or_empty(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::canonical(p, ec);
  return ec ? fs::path() : c;
}

// The file of the object this code was linked into: dladdr's link map names a shared library
// as the loader found it; the main program has an empty name there (dli_fname would be its
// argv[0], which may be a bare name found on PATH), so /proc/self/exe stands for it.
fs::path find_this_object() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&anchor), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) == 0)
    return {};
  const bool main_program = map == nullptr || map->l_name == nullptr || map->l_name[0] == '\0';
  return canonical_or_empty(main_program ? fs::path("/proc/self/exe") : fs::path(map->l_name));
}

const fs::path& this_object() {
  static const fs::path object = find_this_object();
  return object;
}

// Whether `object` lies in the build tree this file was compiled for (a component-wise
// prefix of canonical paths: build/ci is not a prefix of build/ci-old/...).
bool in_build_tree(const fs::path& object) {
  if (std::string_view(SINEW_BUILD_DIR).empty() || object.empty()) return false;
  const fs::path build = canonical_or_empty(SINEW_BUILD_DIR);
  if (build.empty()) return false;
  auto o = object.begin();
  for (auto b = build.begin(); b != build.end(); ++b, ++o)
    if (o == object.end() || *o != *b) return false;
  return true;
}

// The source tree's folder of each resource (the layout differs from an installed root's).
const char* source_folder(Resource kind) {
  switch (kind) {
    case Resource::stdlib:
      return "stdlib";
    case Resource::diagnostics:
      return "docs/diagnostics";
    case Resource::guides:
      return "docs";
    case Resource::web:
      return "web/dist";  // never built there: the bundle goes to the build tree's share/
  }
  return "";
}

}  // namespace

const char* resource_name(Resource kind) {
  switch (kind) {
    case Resource::stdlib:
      return "stdlib";
    case Resource::diagnostics:
      return "diagnostics";
    case Resource::guides:
      return "guides";
    case Resource::web:
      return "web";
  }
  return "";
}

std::vector<std::string> resource_candidates(Resource kind) {
  std::vector<std::string> out;
  const std::string name = resource_name(kind);
  if (const char* env = std::getenv("SINEW_PATH")) {
    std::string_view list = env;
    while (!list.empty()) {
      const size_t colon = list.find(':');
      const std::string_view root = list.substr(0, colon);
      if (!root.empty()) out.push_back((fs::path(root) / name).string());
      list = colon == std::string_view::npos ? std::string_view() : list.substr(colon + 1);
    }
  }
  const fs::path& object = this_object();
  if (!object.empty()) {
    const fs::path dir = object.parent_path();  // bin/, lib/ or lib/<multiarch>/
    out.push_back((dir.parent_path() / "share" / "sinew" / name).string());
    if (dir.parent_path().filename().string().starts_with("lib"))
      out.push_back((dir.parent_path().parent_path() / "share" / "sinew" / name).string());
  }
  if (in_build_tree(object) && !std::string_view(SINEW_SOURCE_DIR).empty())
    out.push_back((fs::path(SINEW_SOURCE_DIR) / source_folder(kind)).string());
  return out;
}

std::string resource_dir(Resource kind) {
  for (const std::string& dir : resource_candidates(kind)) {
    std::error_code ec;
    if (fs::is_directory(dir, ec)) return dir;
  }
  return {};
}

}  // namespace sinew::support
