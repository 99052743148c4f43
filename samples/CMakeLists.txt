add_executable(pcl_gamma_reconstruct pcl_gamma_reconstruct.cpp mesh_files.cpp)
target_link_libraries(pcl_gamma_reconstruct PRIVATE pcl_gamma ${PCL_LIBRARIES})
target_include_directories(pcl_gamma_reconstruct SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(pcl_gamma_reconstruct PRIVATE
  PCL_GAMMA_SAMPLE_CLOUD="${PROJECT_SOURCE_DIR}/test/data/bunny.pcd")
target_compile_options(pcl_gamma_reconstruct PRIVATE ${PCL_GAMMA_WARNINGS})
install(TARGETS pcl_gamma_reconstruct RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
