// The pipeline compiled for Intensity8Target (fxr_measure).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#include "measure/measure_targets.hpp"

FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER(Intensity8Target);

FXR_END_NAMESPACE
