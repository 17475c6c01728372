foothold_add_module(features
  SOURCES feature_table.cpp terrain_coefficients.cpp terrain_descriptors.cpp
  DEPENDS foothold::grid Eigen3::Eigen)
# The per-cell loops are written branch-free so that the compiler can
# vectorise them; GCC does so only when std::sqrt need not set errno and
# comparisons need not preserve floating-point exception flags. Nothing in
# foothold reads errno or the FP exception flags. -ffp-contract=off keeps
# a·b + c as two rounded operations (no FMA), so the vectorised loops, the
# scalar single-cell path and the CPU-specific clones (AVX2, AVX-512) give
# bit-identical results. None of these flags reassociates or changes an
# IEEE result.
target_compile_options(foothold_features PRIVATE
  -fno-math-errno -fno-trapping-math -ffp-contract=off)
