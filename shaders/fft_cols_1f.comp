#version 460
// Column FFT (intermediate -> data), one complex number (vec2) per element; see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_FIELDS 1
#define FFT_COLS 1
#include "shared/fft.h"
