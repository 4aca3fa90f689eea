fictel_add_test(test_fic
  SOURCES fic_profile_test.cpp fic_spring_test.cpp fic_passivity_test.cpp nlpd_test.cpp
          fic_law_variants_test.cpp
  CORE LIBS fictel_test_alloc_counter
  LABELS unit)
