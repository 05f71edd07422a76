// Loads libbumpview_oiio.so (imaging/oiio_module.cpp) on first use: imaging/oiio_api.h.
#include <string>

#include <dlfcn.h>

#include "core/shared_library.h"
#include "imaging/oiio_api.h"

namespace bumpview::imaging::oiio {
namespace {

struct Loaded {
    const Api* api = nullptr;
    std::string reason;
};

// $BUMPVIEW_OIIO_MODULE when set, else the module this build made, else its file name on the
// dynamic loader's search path (core::openLibrary).
Loaded load() {
    const core::OpenedLibrary library =
        core::openLibrary("BUMPVIEW_OIIO_MODULE", BUMPVIEW_OIIO_MODULE_PATH, BUMPVIEW_OIIO_MODULE_NAME);
    if (library.handle == nullptr) return {nullptr, library.reason};
    const auto* entry = static_cast<const Api*>(::dlsym(library.handle, kEntrySymbol));
    if (entry == nullptr) return {nullptr, library.path + " has no " + kEntrySymbol};
    if (entry->version != kApiVersion)
        return {nullptr, library.path + " is version " + std::to_string(entry->version) + ", not " +
                             std::to_string(kApiVersion)};
    return {entry, {}};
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
