// The pipeline's templates compiled for MonoPagesTarget, once: render() and render_bands() (and the
// scene forms) for main.cpp and for the example's test (tests/examples/), which call them through
// <fxr/fxr.hpp> alone. A program of one file needs no such file (its calls instantiate what they
// use); in a program of several, the one file that includes <fxr/custom_target.hpp> compiles the
// pipeline, instead of every file that renders.
#include <fxr/custom_target.hpp>

#include "mono_pages_target.hpp"

FXR_BEGIN_NAMESPACE

FXR_INSTANTIATE_RENDER_BANDS(MonoPagesTarget);

FXR_END_NAMESPACE
