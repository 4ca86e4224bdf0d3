// The pipeline compiled for the built-in Gray8Target (config.hpp: FXR_TARGET_GRAY8).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#if FXR_TARGET_GRAY8
FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER_BANDS(Gray8Target);

FXR_END_NAMESPACE
#endif
