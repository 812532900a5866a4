# The studio soak (docs/testing.md, "Studio soak"): random commands, undo, redo, save and reopen on one
# document for a given time, checked after every step. GL-free: it builds with -DLIKENESS_STUDIO=OFF.
add_executable(likeness_soak studio_soak.cpp)
target_link_libraries(likeness_soak PRIVATE likeness::document likeness::options)
target_include_directories(likeness_soak PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Two minutes under the sanitizers (the CI's sanitizer build), about 20 s otherwise; one fixed seed, so a
# failure in CI replays exactly (runs by hand take a fresh seed). On the sample case when it is prepared.
if(LIKENESS_SANITIZE)
  set(LIKENESS_SOAK_SECONDS 120)
else()
  set(LIKENESS_SOAK_SECONDS 20)
endif()
add_test(NAME likeness_soak COMMAND likeness_soak --seconds ${LIKENESS_SOAK_SECONDS} --seed 20261220)
math(EXPR soak_timeout "${LIKENESS_SOAK_SECONDS} * 3 + 120")
set_tests_properties(likeness_soak PROPERTIES LABELS "document;soak;slow" TIMEOUT ${soak_timeout}
                     ENVIRONMENT "LIKENESS_SAMPLE_DIR=${LIKENESS_SAMPLE_DIR}")
