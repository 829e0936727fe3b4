#version 460
// Column FFT (buffer -> image2DArray, dispatch z = layer); see shared/fft.h.
#extension GL_GOOGLE_include_directive : require
#define FFT_ARRAY 1
#define FFT_COLS 1
#include "shared/fft.h"
