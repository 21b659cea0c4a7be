// Where sinew's data files are at run time: the stdlib modules, the `sinew explain` pages and
// the `sinew help` guides. Found relative to the running library or executable, so an
// installed (and moved) package finds its own files, never the source tree it was built from.
#pragma once
#include <string>
#include <vector>

namespace sinew::support {

enum class Resource {
  stdlib,       ///< `import NAME` reads NAME.sinew here
  diagnostics,  ///< `sinew explain CODE` reads CODE.md here
  guides,       ///< `sinew help TOPIC` reads TOPIC.md here
  web,          ///< `sinew studio` serves its page (index.html, studio.js) from here
};

/// The folder name of `kind` inside a resource root ("stdlib", "diagnostics", "guides", "web").
const char* resource_name(Resource kind);

/// The folders that may hold `kind`, in the order they are tried:
/// 1. ROOT/<name> for each ROOT of the environment variable SINEW_PATH (':'-separated);
/// 2. P/share/sinew/<name>, P the parent of the folder of the object this code runs in
///    (libsinew.so, or the executable it is linked into: `bin/sinew` and `lib/libsinew.so` of
///    one prefix agree), then, for an object in lib/<multiarch>/, the parent of lib/;
/// 3. only when that object lies inside the build tree it was built in: the source tree's
///    folder (stdlib/, docs/diagnostics/, docs/), so builds work without installing. (The
///    page's bundle is built into BUILD/share/sinew/web, which step 2 finds from BUILD/bin.)
std::vector<std::string> resource_candidates(Resource kind);

/// The first of resource_candidates(kind) that is a folder; empty when none is.
std::string resource_dir(Resource kind);

}  // namespace sinew::support
