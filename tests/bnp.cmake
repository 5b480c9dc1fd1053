# Branch-and-prune solver (book Sect. 3.3): interval evaluation, quadratic form, contractors,
# Algorithm 3.1 with its threads and limits.
singularis_test(test_bnp
  solver/IntervalEvaluationTest.cpp
  solver/QuadraticFormTest.cpp
  solver/ContractorTest.cpp
  solver/BranchAndPruneTest.cpp
  solver/AffineEliminationTest.cpp
)
