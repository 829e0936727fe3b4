#version 460
// Row FFT (data -> intermediate), two complex numbers (vec4) per element; see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_FIELDS 2
#include "shared/fft.h"
