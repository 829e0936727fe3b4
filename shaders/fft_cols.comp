#version 460
// Column FFT (intermediate -> data), two complex numbers (vec4) per element; see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_FIELDS 2
#define FFT_COLS 1
#include "shared/fft.h"
