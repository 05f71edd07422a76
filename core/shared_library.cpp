#include "core/shared_library.h"

#include <cstdlib>

#include <dlfcn.h>

namespace bumpview::core {

namespace {

OpenedLibrary openPath(const char* path) {
    OpenedLibrary library;
    library.path = path;
    library.handle = ::dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (library.handle == nullptr) {
        const char* error = ::dlerror();
        library.reason = error != nullptr ? std::string{error} : "cannot load " + library.path;
    }
    return library;
}

}  // namespace

OpenedLibrary openLibrary(const char* variable, const char* builtPath, const char* fileName) {
    const char* chosen = std::getenv(variable);
    if (chosen != nullptr && *chosen != '\0') return openPath(chosen);
    OpenedLibrary built = openPath(builtPath);
    if (built.handle != nullptr) return built;
    OpenedLibrary searched = openPath(fileName);
    return searched.handle != nullptr ? searched : built;
}

}  // namespace bumpview::core
