add_library(ksobi_sampling observation.cc sampler.cc)
target_link_libraries(ksobi_sampling PUBLIC ksobi_skill ksobi_sim)

ksobi_add_test(ksobi_sampling_test
  SOURCES test/sampler_test.cc test/observation_test.cc
  LIBS ksobi_sampling ksobi_sim_mujoco)
