// The pipeline compiled for the built-in Rgb565Target (config.hpp: FXR_TARGET_RGB565).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_RGB565
FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER_BANDS(Rgb565Target);

FXR_END_NAMESPACE
#endif
