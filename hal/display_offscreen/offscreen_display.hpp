// The offscreen display backend: Mesa's surfaceless EGL platform (or the device platform),
// a GLES 3 context with no surface, an RGBA8 + depth/stencil FBO as the render target and
// glReadPixels read-back. Runs on machines with no GPU and no /dev/dri through llvmpipe; used
// by tests, benchmarks and tools/preview. See hal/display_offscreen/README.md.
#pragma once

#include <memory>

#include "hal/display.hpp"

namespace kiosk::hal {

enum class EglPlatform {
  kSurfaceless,  // EGL_PLATFORM_SURFACELESS_MESA (default; fastest to initialise here)
  kDevice,       // EGL_PLATFORM_DEVICE_EXT, first device eglQueryDevicesEXT returns
};

struct OffscreenDisplayOptions {
  int width_px = 1920;
  int height_px = 1080;
  EglPlatform platform = EglPlatform::kSurfaceless;
};

// Every EGL/GL call is checked; an error names the call that failed and the EGL/GL error code.
Result<std::unique_ptr<Display>> open_offscreen_display(const OffscreenDisplayOptions& options);

}  // namespace kiosk::hal
