# The translucency fit against path-traced references: the only part that links NLopt.
add_library(lucent_fit STATIC translucency_fit.cpp)
target_link_libraries(lucent_fit PUBLIC lucent_pipeline PRIVATE NLopt::nlopt)
