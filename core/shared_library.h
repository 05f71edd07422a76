#pragma once

#include <string>

namespace bumpview::core {

/// A shared library opened for the life of the process, or why none could be.
struct OpenedLibrary {
    void* handle = nullptr;  ///< From dlopen(RTLD_NOW | RTLD_LOCAL); nullptr when none opened.
    std::string path;        ///< The path or file name that opened (for messages about its symbols).
    std::string reason;      ///< dlerror()'s message when none opened.
};

/// Opens the library that $`variable` names when it is set and not empty (then only that), else
/// `builtPath` (the file this build was configured with), else `fileName` on the dynamic loader's
/// search path (a moved build or an installed copy). When neither of the last two opens, the
/// reason is the built path's. The handle is never closed. Used for the libraries bumpview loads
/// on first use rather than links (OSMesa, the OpenImageIO module: spec/rendering.md, spec/imaging.md).
OpenedLibrary openLibrary(const char* variable, const char* builtPath, const char* fileName);

}  // namespace bumpview::core
