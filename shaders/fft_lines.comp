#version 460
// Line FFT on image2D; see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#include "shared/fft.h"
