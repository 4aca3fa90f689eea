fictel_add_test(test_replica_fic
  SOURCES fic_profile_test.cpp fic_spring_test.cpp fic_passivity_test.cpp nlpd_test.cpp
          fic_alloc_counter.cpp
  LABELS unit)
fictel_add_test(test_interaction_terms SOURCES interaction_terms_test.cpp LABELS unit)
fictel_add_test(test_interaction_controller SOURCES interaction_controller_test.cpp LABELS unit)
