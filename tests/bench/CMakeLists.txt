# Benchmark programs: plain executables that print tables, not CTest tests.
#   cmake --build build --target likeness_bench_fitting && build/bin/likeness_bench_fitting [--quick]
add_executable(likeness_bench_fitting fitting_bench.cpp)
target_link_libraries(likeness_bench_fitting PRIVATE likeness::fitting likeness::spline likeness::mesh likeness::core
                                                     likeness::options TBB::tbb)
