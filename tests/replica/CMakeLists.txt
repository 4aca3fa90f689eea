fictel_add_test(test_replica_fic
  SOURCES fic_profile_test.cpp fic_spring_test.cpp fic_passivity_test.cpp nlpd_test.cpp
  LABELS unit)
