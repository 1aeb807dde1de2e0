# libFuzzer targets (clang only): configure with the `fuzz` preset, run with tools/run_fuzz.sh.
# The whole build is instrumented for coverage and ASan + UBSan (top-level CASTOR_FUZZ); only
# these executables link the libFuzzer driver. System libraries (toml++, urdfdom, TinyXML,
# assimp) are not instrumented: their code runs under the fuzzer, without coverage feedback.
foreach(target fuzz_scene fuzz_urdf fuzz_sweep_spec)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE castor::core)
  target_compile_definitions(${target} PRIVATE CASTOR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# The scene target also runs the reference's step-stability check on each accepted scene.
target_link_libraries(fuzz_scene PRIVATE castor::bullet)
# The sweep target validates what it accepts through the scene loader and the run checks.
target_link_libraries(fuzz_sweep_spec PRIVATE castor::app)
