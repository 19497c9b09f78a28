# Optimizer adapters: NLopt (C API with an exception firewall) and Ceres (header template).
add_library(ehs_optimizers nlopt_adapter.cpp)
add_library(ehs::optimizers ALIAS ehs_optimizers)
target_include_directories(ehs_optimizers PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(ehs_optimizers PUBLIC cxx_std_20)
target_link_libraries(ehs_optimizers PUBLIC ehs::ehs NLopt::nlopt Ceres::ceres)
