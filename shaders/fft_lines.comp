#version 460
// Row FFT (image2D -> buffer); see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#include "shared/fft.h"
