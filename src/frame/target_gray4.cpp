// The pipeline compiled for the built-in 4-bit grey target, nearest or dithered (config.hpp:
// FXR_TARGET_GRAY4).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_GRAY4
FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER_BANDS(Gray4Target);

FXR_END_NAMESPACE
#endif
