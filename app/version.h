#pragma once
// The version `easel --version` prints and every rendered file records: the project version and the git
// commit it was built from ("0.1.0 (7c3d2e1a9b)"; "-dirty" when the tree had uncommitted changes).
#include <string>

namespace easel::app {

std::string versionString();

} // namespace easel::app
