#version 460
// Column FFT (buffer -> image2D); see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_COLS 1
#include "shared/fft.h"
