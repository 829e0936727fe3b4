#version 460
// Row FFT (image2DArray -> buffer, dispatch z = layer); see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_ARRAY 1
#include "shared/fft.h"
