// Loads libbumpview_oiio.so (imaging/oiio_module.cpp) on first use: imaging/oiio_api.h.
#include <cstdlib>
#include <string>

#include <dlfcn.h>

#include "imaging/oiio_api.h"

namespace bumpview::imaging::oiio {
namespace {

struct Loaded {
    const Api* api = nullptr;
    std::string reason;
};

// One path; the handle stays open for the life of the process.
Loaded loadFrom(const std::string& path) {
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (handle == nullptr) {
        const char* error = ::dlerror();
        return {nullptr, error != nullptr ? std::string{error} : "cannot load " + path};
    }
    const auto* entry = static_cast<const Api*>(::dlsym(handle, kEntrySymbol));
    if (entry == nullptr) return {nullptr, path + " has no " + kEntrySymbol};
    if (entry->version != kApiVersion)
        return {nullptr, path + " is version " + std::to_string(entry->version) + ", not " + std::to_string(kApiVersion)};
    return {entry, {}};
}

// $BUMPVIEW_OIIO_MODULE when set, else the module this build made, else the dynamic loader's
// search (LD_LIBRARY_PATH) for its file name: a moved build or an installed copy.
Loaded load() {
    const char* chosen = std::getenv("BUMPVIEW_OIIO_MODULE");
    if (chosen != nullptr && *chosen != '\0') return loadFrom(chosen);
    Loaded built = loadFrom(BUMPVIEW_OIIO_MODULE_PATH);
    if (built.api != nullptr) return built;
    Loaded searched = loadFrom(BUMPVIEW_OIIO_MODULE_NAME);
    return searched.api != nullptr ? searched : built;
}

}  // namespace

const Api* api(std::string* reason) {
    static const Loaded loaded = [] {
        Loaded result = load();
        if (result.api == nullptr) result.reason = "the image library cannot be loaded (" + result.reason + ")";
        return result;
    }();
    if (reason != nullptr) *reason = loaded.reason;
    return loaded.api;
}

}  // namespace bumpview::imaging::oiio
