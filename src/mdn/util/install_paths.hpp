// Where mdn finds what it ships (the trained models, the 3D viewer's script), whether it runs from
// its build tree or from an installed prefix (`cmake --install`), and its version.
// Public header (include/mdn/mdn.hpp).
//
// Contract. An installation keeps its data in PREFIX/share/mdn/ (models/, viewer/). The code
// finds it from the file it was loaded from (the `mdn` binary, libmdn.so, the Python module):
// the first of that file's folder and its four parents that holds share/mdn/WHAT. In a build tree
// no such folder exists and the build's own paths apply. Environment variables come first
// ($MDN_MODELS for the models). A program that links the installed static library is not inside
// the installation: find_package(mdn) defines the macro MDN_MODELS_DIR for it.
#pragma once

#include <string>

namespace mdn {

/// "0.1.0": the project version.
const char* version();

/// PREFIX/share/mdn/`what` of the installation this code was loaded from; empty when it was not
/// loaded from one (a build tree) or the folder is absent.
std::string installed_data_dir(const std::string& what);

/// The shipped models: $MDN_MODELS, else the installation's share/mdn/models, else the source
/// tree's models/ folder the build was made from.
std::string default_models_dir();

}  // namespace mdn
