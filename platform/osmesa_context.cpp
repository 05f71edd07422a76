#include "platform/osmesa_context.h"

#include <cstdint>
#include <string>
#include <vector>

#include <GL/osmesa.h>
#include <dlfcn.h>

#include "core/shared_library.h"

namespace bumpview::platform {

namespace {

// OSMesa (and LLVM behind it) is loaded with dlopen when the first context is made, not linked:
// relocating them took every bumpview process about 60 ms before main, `info` and `convert`
// included (spec/rendering.md, "Loading OSMesa"). These are the four calls made of it.
struct OsMesa {
    decltype(&OSMesaCreateContextAttribs) createContextAttribs = nullptr;
    decltype(&OSMesaDestroyContext) destroyContext = nullptr;
    decltype(&OSMesaMakeCurrent) makeCurrent = nullptr;
    decltype(&OSMesaGetProcAddress) getProcAddress = nullptr;
    std::string reason;  ///< Why it could not be loaded; empty when it was.
};

template <class F>
bool resolve(void* handle, const std::string& path, const char* name, F& out, std::string& reason) {
    out = reinterpret_cast<F>(::dlsym(handle, name));
    if (out == nullptr) reason = path + " has no " + name;
    return out != nullptr;
}

// $BUMPVIEW_OSMESA_LIBRARY when set, else the library this build was configured with, else its
// file name on the dynamic loader's search path (core::openLibrary).
OsMesa load() {
    OsMesa api;
    const core::OpenedLibrary library =
        core::openLibrary("BUMPVIEW_OSMESA_LIBRARY", BUMPVIEW_OSMESA_LIBRARY_PATH, BUMPVIEW_OSMESA_LIBRARY_NAME);
    void* const handle = library.handle;
    if (handle == nullptr) {
        api.reason = library.reason;
    } else if (resolve(handle, library.path, "OSMesaCreateContextAttribs", api.createContextAttribs, api.reason) &&
               resolve(handle, library.path, "OSMesaDestroyContext", api.destroyContext, api.reason) &&
               resolve(handle, library.path, "OSMesaMakeCurrent", api.makeCurrent, api.reason) &&
               resolve(handle, library.path, "OSMesaGetProcAddress", api.getProcAddress, api.reason)) {
        return api;
    }
    OsMesa missing;  // none of its calls, so that nothing is used of a library that lacks one
    missing.reason = "cannot load OSMesa (" + api.reason + ")";
    return missing;
}

const OsMesa& osMesa() {
    static const OsMesa api = load();
    return api;
}

}  // namespace

struct OsMesaContext::Impl {
    OSMesaContext context = nullptr;
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels;
};

std::unique_ptr<OsMesaContext> OsMesaContext::create(int width, int height, std::string& error) {
    if (width <= 0 || height <= 0) {
        error = "context size must be positive, got " + std::to_string(width) + "x" + std::to_string(height);
        return nullptr;
    }
    const OsMesa& api = osMesa();
    if (api.createContextAttribs == nullptr) {
        error = api.reason;
        return nullptr;
    }
    // A compatibility profile: the fixed-function bump techniques (emboss, dot3)
    // share the context with the GLSL ones.
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_COMPAT_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              4,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              5,
                              0};
    OSMesaContext context = api.createContextAttribs(attributes, nullptr);
    if (context == nullptr) {
        error = "OSMesa could not create an OpenGL 4.5 compatibility context";
        return nullptr;
    }
    auto impl = std::make_unique<Impl>();
    impl->context = context;
    impl->width = width;
    impl->height = height;
    impl->pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4u);
    return std::unique_ptr<OsMesaContext>(new OsMesaContext(std::move(impl)));
}

OsMesaContext::OsMesaContext(std::unique_ptr<Impl> impl) : impl_{std::move(impl)} {}

OsMesaContext::~OsMesaContext() {
    if (impl_ && impl_->context != nullptr) osMesa().destroyContext(impl_->context);
}

bool OsMesaContext::makeCurrent() {
    return osMesa().makeCurrent(impl_->context, impl_->pixels.data(), GL_UNSIGNED_BYTE, impl_->width,
                                impl_->height) == GL_TRUE;
}

int OsMesaContext::width() const { return impl_->width; }
int OsMesaContext::height() const { return impl_->height; }

GlProc OsMesaContext::procAddress(const char* name) {
    const OsMesa& api = osMesa();
    return api.getProcAddress != nullptr ? api.getProcAddress(name) : nullptr;
}

}  // namespace bumpview::platform
