# water/: CPU half of snell's water (spectra, spreading, dispersion, initial
# amplitudes h0, double-precision references). Pure C++, no Vulkan.
add_library(snell_water STATIC
  dispersion.cpp
  phillips.cpp
  pierson_moskowitz.cpp
  jonswap.cpp
  tma.cpp
  spectrum.cpp
  spreading.cpp
  hs.cpp
  rng.cpp
  ocean_params.cpp
  amplitudes.cpp
  dft_reference.cpp
  ocean_reference.cpp
  phase.cpp
  gerstner.cpp
  gerstner_query.cpp
  ripples.cpp
  ripples_reference.cpp
  surface_march.cpp
  sines.cpp
  projected_grid.cpp
  grid_mesh.cpp
)
target_link_libraries(snell_water PUBLIC glm::glm fmt::fmt snell_base)
