// The pipeline compiled for FaceIdTarget (fxr_measure).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#include "measure/measure_targets.hpp"

FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER(FaceIdTarget);

FXR_END_NAMESPACE
