fictel_add_test(test_qp SOURCES dense_qp_unit_test.cpp CORE LABELS unit)
# Allocation counting overrides the global operator new, so it lives in its own executable.
fictel_add_test(test_qp_no_alloc SOURCES dense_qp_no_alloc_test.cpp random_qp.cpp CORE
                LIBS fictel_test_alloc_counter LABELS unit)
if(TARGET fictel_alglib)
  fictel_add_test(test_qp_random SOURCES dense_qp_random_test.cpp random_qp.cpp alglib_reference.cpp
                  LIBS fictel_alglib LABELS property)
  fictel_add_test(test_qp_sparse_hessian SOURCES dense_qp_sparse_hessian_test.cpp random_qp.cpp
                  alglib_reference.cpp LIBS fictel_alglib LABELS property)
endif()
# The Maros–Meszaros small set (public data converted into data/maros_meszaros/).
fictel_add_test(test_qp_maros SOURCES maros_meszaros_test.cpp maros_meszaros.cpp CORE LABELS maros)
fictel_add_test(test_qp_truthful_status SOURCES dense_qp_truthful_status_test.cpp random_qp.cpp CORE
                LABELS property)
fictel_add_test(test_qp_small_path SOURCES dense_qp_small_path_test.cpp random_qp.cpp CORE
                LABELS property)
