# Benchmark programs: plain executables that print tables, not CTest tests.
#   cmake --build build --target likeness_bench_fitting && build/bin/likeness_bench_fitting [--quick]
add_executable(likeness_bench_fitting fitting_bench.cpp)
target_link_libraries(likeness_bench_fitting PRIVATE likeness::fitting likeness::spline likeness::mesh likeness::core
                                                     likeness::options TBB::tbb)

# Ray and closest-point queries on a ~1.3 M-triangle mesh:
#   cmake --build build --target likeness_bench_raycast && build/bin/likeness_bench_raycast [--quick]
add_executable(likeness_bench_raycast raycast_bench.cpp)
target_link_libraries(likeness_bench_raycast PRIVATE likeness::raycast likeness::mesh likeness::core
                                                     likeness::options TBB::tbb)

# The CT segmentation pipeline on cthead and on a synthetic 512 x 512 x 300 CT:
#   cmake --build build --target likeness_bench_segment && build/bin/likeness_bench_segment [--quick]
add_executable(likeness_bench_segment segment_bench.cpp)
target_link_libraries(likeness_bench_segment PRIVATE likeness::volume likeness::mesh likeness::core likeness::options
                                                     TBB::tbb)

# A reconstruction's speed with the default template (assets/templates/ict-head.json), with and without its prior:
#   cmake --build build --target likeness_bench_reconstruct && build/bin/likeness_bench_reconstruct
add_executable(likeness_bench_reconstruct reconstruct_bench.cpp)
target_link_libraries(likeness_bench_reconstruct PRIVATE likeness::reconstruction likeness::options TBB::tbb)
target_compile_definitions(likeness_bench_reconstruct PRIVATE LIKENESS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Reconstruction accuracy against the true skin on mean-skull-skin and cthead (../shared/data):
#   cmake --build build --target likeness_bench_accuracy && build/bin/likeness_bench_accuracy
add_executable(likeness_bench_accuracy accuracy_bench.cpp)
target_link_libraries(likeness_bench_accuracy PRIVATE likeness::reconstruction likeness::evaluation likeness::volume likeness::options TBB::tbb)
target_compile_definitions(likeness_bench_accuracy PRIVATE LIKENESS_BENCH_SAMPLE_DIR="${CMAKE_BINARY_DIR}/sample"
                                                           LIKENESS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The growth model: validation on ../shared/data/growth-heads and speed (1 M-vertex grow, 500 k brush stroke):
#   cmake --build build --target likeness_bench_growth && build/bin/likeness_bench_growth [--quick]
add_executable(likeness_bench_growth growth_bench.cpp)
target_link_libraries(likeness_bench_growth PRIVATE likeness::growth likeness::options TBB::tbb)
target_compile_definitions(likeness_bench_growth PRIVATE LIKENESS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The automatic landmarks against the manual placements of tests/data/forensic/manual-landmarks (mean-skull-skin
# and cthead from ../shared/data):
#   cmake --build build --target likeness_bench_landmarks && build/bin/likeness_bench_landmarks
add_executable(likeness_bench_landmarks landmark_bench.cpp)
target_link_libraries(likeness_bench_landmarks PRIVATE likeness::forensic likeness::evaluation likeness::volume likeness::options TBB::tbb)
target_compile_definitions(likeness_bench_landmarks PRIVATE LIKENESS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The statistical prior: how many identity modes pay for themselves and the calibration of the face's SD,
# on mean-skull-skin (tuning) and cthead (validation) from ../shared/data:
#   cmake --build build --target likeness_bench_prior && build/bin/likeness_bench_prior [--template T.json]
add_executable(likeness_bench_prior prior_bench.cpp)
target_link_libraries(likeness_bench_prior PRIVATE likeness::reconstruction likeness::evaluation likeness::volume likeness::options TBB::tbb)
target_compile_definitions(likeness_bench_prior PRIVATE LIKENESS_BENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
