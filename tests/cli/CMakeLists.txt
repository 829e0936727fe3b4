# Command-line tests: exit codes and messages for bad input, --help on every
# command, the files `snell render` writes. Rendering runs with --validate.
set(SNELL_BIN $<TARGET_FILE:snell>)
set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/expect.sh)
set(SCENE ${CMAKE_SOURCE_DIR}/scenes/default.json)
set(TMP ${CMAKE_CURRENT_BINARY_DIR}/tmp)
file(MAKE_DIRECTORY ${TMP})
file(WRITE ${TMP}/broken.json "{\n  \"camera\": {\n    \"fov_y_deg\": 60,,\n  }\n}\n")
file(WRITE ${TMP}/unknown_key.json "{ \"camera\": { \"fovy\": 60 } }\n")

function(snell_cli_test name code regex)
  add_test(NAME cli.${name} COMMAND ${EXPECT} ${code} "${regex}" -- ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "cli" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
endfunction()

# --help everywhere
snell_cli_test(help 0 "usage: snell" ${SNELL_BIN} --help)
snell_cli_test(render_help 0 "--out" ${SNELL_BIN} render --help)
snell_cli_test(devices_help 0 "usage" ${SNELL_BIN} devices --help)
snell_cli_test(scene_fields_help 0 "usage" ${SNELL_BIN} scene-fields --help)
snell_cli_test(scene_fields 0 "camera.fov_y_deg" ${SNELL_BIN} scene-fields)
snell_cli_test(devices 0 "\\[0\\]" ${SNELL_BIN} devices)

snell_cli_test(water_help 0 "--out" ${SNELL_BIN} water --help)
snell_cli_test(water_fft 0 "fft 64x64 patch 256 m at t = 2.5 s .*Hs measured [0-9.]+ m, theory [0-9.]+ m" ${SNELL_BIN} water ${CMAKE_SOURCE_DIR}/scenes/fft-ocean.json --time 2.5 --out ${TMP}/water.exr
               --set water.resolution=64 --validate)
snell_cli_test(water_bad_resolution 2 "water.resolution.*100" ${SNELL_BIN} water ${CMAKE_SOURCE_DIR}/scenes/fft-ocean.json
               --out ${TMP}/w2.exr --set water.resolution=100)
snell_cli_test(water_negative_wind 2 "water.wind_speed" ${SNELL_BIN} water ${CMAKE_SOURCE_DIR}/scenes/fft-ocean.json
               --out ${TMP}/w3.exr --set water.wind_speed=-3)
# The sidecar's Hs: the GPU field against this run's own draws (Parseval in
# double, float FFT precision: 1e-5) and against the spectrum's expectation for
# this grid within 4 sampling standard deviations of the random amplitudes.
add_test(NAME cli.water_sidecar COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_water_sidecar.py ${TMP}/water.json 64 256)
set_tests_properties(cli.water_sidecar PROPERTIES DEPENDS cli.water_fft LABELS cli)

# Fail fast: what the scene asks beyond the device or the host-memory cap is
# refused before any work (exit 2 within 3 s), naming the field, value and
# limit. Device limits are lavapipe's (--device llvmpipe), so the verdict does
# not depend on the machine's GPU.
function(snell_fast_test name regex)
  snell_cli_test(${name} 2 "${regex}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "XDG_RUNTIME_DIR=/tmp;EXPECT_TIMEOUT=3")
endfunction()
snell_fast_test(fail_fast_ocean_memory "water.resolution = 4096 with water.cascades = 4 needs about 12.00 GiB.*cap of 4.00 GiB"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --set water.model=fft --set water.resolution=4096
                --set water.cascades=4)
snell_fast_test(fail_fast_ocean_memory_water "water.resolution = 4096 with water.cascades = 4"
                ${SNELL_BIN} water ${CMAKE_SOURCE_DIR}/scenes/fft-ocean.json --out ${TMP}/w4.exr
                --set water.resolution=4096 --set water.cascades=4)
snell_fast_test(fail_fast_ocean_shared_memory "water.resolution = 4096: .*maxComputeSharedMemorySize = 32768"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --device llvmpipe --set water.model=fft
                --set water.resolution=4096)
snell_fast_test(fail_fast_render_size "render.width x render.height = 16384 x 16384 needs a 4.00 GiB.*maxMemoryAllocationSize"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --device llvmpipe --size 16384x16384)
snell_fast_test(fail_fast_camera_overflow "camera.target - camera.position = .* overflows double precision.*camera.position = \\[1e\\+308"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --set "camera.position=[1e308,1e308,1e308]")
snell_fast_test(fail_fast_msaa_samples "render.msaa = 2: 'llvmpipe.*' renders colour and depth with 1, 4 samples"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --device llvmpipe --set render.msaa=2)
snell_cli_test(scene_fields_device_msaa 0 "render.msaa +1 \\| 4"
               ${SNELL_BIN} scene-fields --device llvmpipe)
snell_cli_test(scene_fields_device_limits 0 "water.resolution \\(fft\\) +<= 2048"
               ${SNELL_BIN} scene-fields --device llvmpipe)

# Determinism across processes: bit-identical frames from two runs of one command
# (sines over 3 frames at t = 1e7 s; the FFT ocean with two cascades).
add_test(NAME cli.deterministic_sines COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deterministic.sh ${SNELL_BIN} ${SCENE}
         ${TMP}/det_sines --size 96x54 --frames 3 --time 1e7 --validate)
add_test(NAME cli.deterministic_fft COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deterministic.sh ${SNELL_BIN}
         ${CMAKE_SOURCE_DIR}/scenes/fft-ocean.json ${TMP}/det_fft --size 96x54 --set water.cascades=2
         --set water.resolution=64 --validate)
set_tests_properties(cli.deterministic_sines cli.deterministic_fft PROPERTIES LABELS cli ENVIRONMENT XDG_RUNTIME_DIR=/tmp)

# bad input: exit 2, message naming file / field / value
snell_cli_test(missing_scene 2 "no-such-scene.json" ${SNELL_BIN} render ${TMP}/no-such-scene.json --out ${TMP}/o)
snell_cli_test(invalid_json 2 "broken.json:3:" ${SNELL_BIN} render ${TMP}/broken.json --out ${TMP}/o)
# Found by fuzzing (tests/fuzz/regressions/exr/): a 2.5 KB EXR whose 'owner' attribute declares 1.9 GB
# made the reader allocate it (1.65 s, 1.9 GB resident); refused from the header now, at once.
snell_fast_test(exr_attribute_larger_than_file "attribute 'owner' declares 1933541415 bytes but only [0-9]+ remain"
                ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --size 32x16 --set environment.type=exr
                "--set" "environment.path=${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/exr/owner-attribute-1.9GB.exr")
# Found by fuzzing (tests/fuzz/regressions/scene/): a number past double range was an internal error.
snell_cli_test(number_overflow 2 "number-overflow-8e308.json:1:[0-9]+: invalid JSON: number 8e308 is out of the range"
               ${SNELL_BIN} render ${CMAKE_SOURCE_DIR}/tests/fuzz/regressions/scene/number-overflow-8e308.json --out ${TMP}/o)
snell_cli_test(unknown_key 2 "unknown_key.json.*camera.fovy" ${SNELL_BIN} render ${TMP}/unknown_key.json --out ${TMP}/o)
snell_cli_test(unknown_set_path 2 "camera.fovv" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --set camera.fovv=3)
snell_cli_test(set_out_of_range 2 "render.exposure.*-1" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --set render.exposure=-1)
snell_cli_test(set_wrong_type 2 "camera.position" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --set camera.position=up)
snell_cli_test(missing_exr 2 "/nonexistent/env.exr" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o
               --set environment.type=exr --set environment.path=/nonexistent/env.exr)
snell_cli_test(no_device 2 "no-such-gpu.*available" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --device no-such-gpu)
snell_cli_test(device_index 2 "--device 7" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --device 7)
snell_cli_test(bad_size 2 "--size" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --size 0x5)
snell_cli_test(bad_frames 2 "--frames" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --frames many)
snell_cli_test(bad_time 2 "--time" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --time -4)
snell_cli_test(unknown_flag 2 "--bogus" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --bogus)
snell_cli_test(missing_out 2 "--out" ${SNELL_BIN} render ${SCENE})
snell_cli_test(unknown_command 2 "unknown command" ${SNELL_BIN} rendr)

# The default scene switches water models through --set (validated).
foreach(model sines gerstner fft)
  snell_cli_test(default_${model} 0 "frame" ${SNELL_BIN} render ${SCENE} --out ${TMP}/m_${model} --size 64x36
                 --set water.model=${model} --validate)
endforeach()

# Gerstner steepness above the no-loop limit renders, with a warning naming the sum.
snell_cli_test(gerstner_steepness_warning 0 "warning: .*steepness" ${SNELL_BIN} render ${SCENE} --out ${TMP}/g --size 32x16
               --set water.model=gerstner --set water.waves.5.amplitude_m=0.3 --set water.waves.5.steepness=1)

# The shared assets the suite reads: a failure in CI (SNELL_REQUIRE_ASSETS=1), a skip elsewhere.
add_test(NAME cli.shared_assets_present COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/assets_present.sh
         ${SNELL_ASSETS_DIR}/openexr-images ${SNELL_ASSETS_DIR}/openexr-images/damaged)
set_tests_properties(cli.shared_assets_present PROPERTIES LABELS cli SKIP_RETURN_CODE 77)

# A few damaged EXR files through the whole program (the full corpus runs in snell_image_tests).
set(DAMAGED ${SNELL_ASSETS_DIR}/openexr-images/damaged)
if(EXISTS ${DAMAGED})
  foreach(f NULL_pointer asan_heap-oob_7f4d5072b39d_561_5f5e4ef49a581edaf7bf0858fbfcfdd1_exr
          clusterfuzz-testcase-minimized-openexr_exrenvmap_fuzzer-5733310685511680 autofuzz_141647077)
    snell_cli_test(damaged_${f} 2 "${f}" ${SNELL_BIN} render ${SCENE} --out ${TMP}/o --size 32x16
                   --set environment.type=exr --set environment.path=${DAMAGED}/${f})
  endforeach()
else()
  message(STATUS "tests/cli: ${DAMAGED} not found; damaged-EXR CLI tests not registered")
endif()

add_test(NAME cli.render_outputs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/render_outputs.sh ${SNELL_BIN} ${SCENE} ${TMP}/render)
add_test(NAME cli.no_overwrite COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/no_overwrite.sh ${SNELL_BIN} ${SCENE} ${TMP}/keep)
set_tests_properties(cli.render_outputs cli.no_overwrite PROPERTIES LABELS "cli;gpu" ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")

# glTF objects: a missing or broken model exits 2 naming the object, the file and what is wrong.
file(WRITE ${TMP}/cycle.gltf "{\"asset\": {\"version\": \"2.0\"}, \"scene\": 0, \"scenes\": [{\"nodes\": [0]}],\n \"nodes\": [{\"children\": [1]}, {\"children\": [0]}]}\n")
snell_cli_test(gltf_missing 2 "objects.0 \\('m'\\): .*nowhere.glb: glTF file not found" ${SNELL_BIN} render ${SCENE}
               --out ${TMP}/gltf_missing --set objects.0.shape=gltf --set objects.0.name=m
               --set objects.0.path=${TMP}/nowhere.glb)
snell_cli_test(gltf_cycle 2 "cycle.gltf: node 0: is its own ancestor" ${SNELL_BIN} render ${SCENE}
               --out ${TMP}/gltf_cycle --set objects.0.shape=gltf --set objects.0.path=${TMP}/cycle.gltf)
snell_cli_test(objects_bad_size 2 "objects.0.size has 2 numbers; a box takes 3" ${SNELL_BIN} render ${SCENE}
               --out ${TMP}/bad_size --set objects.0.shape=box --set "objects.0.size=[1,2]")

# The reference ray tracer: what it cannot trace exits 2 naming the field, and nothing is written.
snell_cli_test(reference_water 2 "techniques.refraction = reference .*set water.model = none" ${SNELL_BIN} render
               ${SCENE} --out ${TMP}/ref_water --set techniques.refraction=reference)
snell_cli_test(reference_opaque 2 "objects.0 \\('ball'\\).material.type = opaque: the reference traces glass" ${SNELL_BIN}
               render ${SCENE} --out ${TMP}/ref_opaque --set techniques.refraction=reference --set water.model=none
               --set objects.0.name=ball)
snell_cli_test(reference_renders 0 "traced on the CPU" ${SNELL_BIN} render ${SCENE} --out ${TMP}/ref_ok --size 32x18
               --set techniques.refraction=reference --set water.model=none --set objects.0.material.type=mirror)

# snell report --quick (what CI runs): the files, the schema, Schlick's error
# computed again in the checker, the orderings each family promises.
snell_cli_test(report_help 0 "--families" ${SNELL_BIN} report --help)
snell_cli_test(report_unknown_family 2 "unknown family 'foam'; known: fft, grid, fresnel, environment, refraction, screen-refraction, planar-reflection, cube-maps" ${SNELL_BIN} report
               --out ${TMP}/report_bad --families fresnel,foam)
snell_cli_test(report_needs_out 2 "--out DIR is required" ${SNELL_BIN} report)
add_test(NAME cli.report_quick COMMAND ${SNELL_BIN} report --quick --validate --out ${TMP}/report)
# COST: the longest test (70-90 s on 2 cores) starts first under ctest -j, so
# that a fresh clone, with no timings of earlier runs, does not end on it.
set_tests_properties(cli.report_quick PROPERTIES LABELS cli ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" TIMEOUT 300
                     FIXTURES_SETUP snell_report COST 90)
add_test(NAME cli.report_quick_checks COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py ${TMP}/report)
set_tests_properties(cli.report_quick_checks PROPERTIES LABELS cli FIXTURES_REQUIRED snell_report SKIP_RETURN_CODE 77)
