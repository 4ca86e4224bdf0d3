// The pipeline compiled for Levels888Target (fxr_measure).
#include <fxr/config.hpp>
#include <fxr/custom_target.hpp>

#include "measure/measure_targets.hpp"

FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER(Levels888Target);

FXR_END_NAMESPACE
