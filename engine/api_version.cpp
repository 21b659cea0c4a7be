#include "sinew/sinew.hpp"

namespace sinew {

std::string version() { return SINEW_VERSION; }

}  // namespace sinew
