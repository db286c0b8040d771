# libFuzzer targets (clang): every reader of outside bytes. Configure a separate build with
#   CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DPASSO_BUILD_FUZZ=ON -DPASSO_BUILD_GUI=OFF \
#     -DPASSO_BUILD_TESTS=OFF -DPASSO_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined,fuzzer-no-link"
# and run build-fuzz/fuzz/fuzz_<name> fuzz/corpus/<name> -max_total_time=30 (.ci/run does).
function(passo_fuzzer name source)
  add_executable(fuzz_${name} ${source})
  target_link_libraries(fuzz_${name} PRIVATE passo_io passo_core passo_options)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endfunction()

passo_fuzzer(recording_csv fuzz_recording_csv.cpp)
passo_fuzzer(calibration_json fuzz_calibration_json.cpp)
passo_fuzzer(vendor_export fuzz_vendor_export.cpp)
passo_fuzzer(imuline fuzz_decoder.cpp)
passo_fuzzer(xbus fuzz_decoder.cpp)
passo_fuzzer(ximu3 fuzz_decoder.cpp)
target_compile_definitions(fuzz_imuline PRIVATE PASSO_FUZZ_PROTOCOL="imuline")
target_compile_definitions(fuzz_xbus PRIVATE PASSO_FUZZ_PROTOCOL="xbus")
target_compile_definitions(fuzz_ximu3 PRIVATE PASSO_FUZZ_PROTOCOL="ximu3")
