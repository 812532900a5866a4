add_library(likeness_fitting
  fit_plan.cpp
  anderson_acceleration.cpp
  fit_result.cpp
  scattered_update.cpp
  least_norm_solver.cpp
  surface_fitter.cpp
)
add_library(likeness::fitting ALIAS likeness_fitting)
likeness_module(likeness_fitting fitting)
target_link_libraries(likeness_fitting PUBLIC likeness::spline PRIVATE TBB::tbb)
