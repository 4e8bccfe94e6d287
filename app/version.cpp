#include "version.h"

#include "easel_version.h" // generated at build time by app/version.cmake

namespace easel::app {

std::string versionString() {
    return EASEL_VERSION_STRING;
}

} // namespace easel::app
