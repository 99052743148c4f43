find_package(GTest REQUIRED)
include(GoogleTest)

# Tests may include the library's private headers in src/.
function(pcl_gamma_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pcl_gamma Boost::headers GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE ${PCL_GAMMA_WARNINGS})
  target_compile_definitions(${name} PRIVATE
    PCL_GAMMA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PCL_GAMMA_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

pcl_gamma_add_gtest(test_spatial_sort test_spatial_sort.cpp)
pcl_gamma_add_gtest(test_quaternary_heap test_quaternary_heap.cpp)
pcl_gamma_add_gtest(test_flat_array test_flat_array.cpp)
pcl_gamma_add_gtest(test_scratch_list test_scratch_list.cpp)
pcl_gamma_add_gtest(test_xyz_read test_xyz_read.cpp)
pcl_gamma_add_gtest(test_face_sphere test_face_sphere.cpp)
pcl_gamma_add_gtest(test_predicates test_predicates.cpp)
pcl_gamma_add_gtest(test_predicate_stages test_predicate_stages.cpp)
pcl_gamma_add_gtest(test_lens test_lens.cpp)
pcl_gamma_add_gtest(test_delaunay3d test_delaunay3d.cpp)
pcl_gamma_add_gtest(test_delaunay3d_validate test_delaunay3d_validate.cpp)
pcl_gamma_add_gtest(test_delaunay2d test_delaunay2d.cpp)
pcl_gamma_add_gtest(test_constriction test_constriction.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_gamma_constriction test_gamma_constriction.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_hull_check test_hull_check.cpp)
pcl_gamma_add_gtest(test_augmentation_parts test_augmentation_parts.cpp)
pcl_gamma_add_gtest(test_augmentation test_augmentation.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_selection_rule test_selection_rule.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_inflation test_inflation.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_sight_lines test_sight_lines.cpp hamilton_validator.cpp line_crossings.cpp)
pcl_gamma_add_gtest(test_constraints test_constraints.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_constraints2d test_constraints2d.cpp polygon_validator.cpp)
pcl_gamma_add_gtest(test_threads test_threads.cpp hamilton_validator.cpp)
pcl_gamma_add_gtest(test_polygon_validator test_polygon_validator.cpp polygon_validator.cpp)
pcl_gamma_add_gtest(test_reconstruction2d test_reconstruction2d.cpp polygon_validator.cpp)

# package.xml must parse with catkin_pkg (python3-catkin-pkg is a Debian
# package for the system python, hence /usr/bin/python3).
find_program(PCL_GAMMA_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT PCL_GAMMA_SYSTEM_PYTHON)
  find_program(PCL_GAMMA_SYSTEM_PYTHON python3 REQUIRED)
endif()
add_test(NAME package_xml
  COMMAND ${PCL_GAMMA_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/test_package_xml.py
          ${PROJECT_SOURCE_DIR}/package.xml)

# The command-line program, run as a user would.
if(PCL_GAMMA_BUILD_SAMPLES)
  pcl_gamma_add_gtest(test_program test_program.cpp)
  target_compile_definitions(test_program PRIVATE
    PCL_GAMMA_PROGRAM="$<TARGET_FILE:pcl_gamma_reconstruct>")
  add_dependencies(test_program pcl_gamma_reconstruct)

  # The readers and writers of samples/ on their own (PCL's writers make
  # some of the inputs, so they are not checked against themselves).
  pcl_gamma_add_gtest(test_point_files test_point_files.cpp)
  target_link_libraries(test_point_files PRIVATE pcl_gamma_files ${PCL_IO_LIBRARIES})

  # The program's files read back by this directory's own readers.
  pcl_gamma_add_gtest(test_exact_io test_exact_io.cpp mesh_file_reader.cpp hamilton_validator.cpp line_crossings.cpp)
  target_compile_definitions(test_exact_io PRIVATE
    PCL_GAMMA_PROGRAM="$<TARGET_FILE:pcl_gamma_reconstruct>")
  add_dependencies(test_exact_io pcl_gamma_reconstruct)

  # The program's polygons (2D), read back the same way.
  pcl_gamma_add_gtest(test_polygon_files test_polygon_files.cpp mesh_file_reader.cpp polygon_validator.cpp)
  target_compile_definitions(test_polygon_files PRIVATE
    PCL_GAMMA_PROGRAM="$<TARGET_FILE:pcl_gamma_reconstruct>")
  add_dependencies(test_polygon_files pcl_gamma_reconstruct)

  # The program's --constraints option (DESIGN §1.5), its files read back.
  pcl_gamma_add_gtest(test_constraint_files test_constraint_files.cpp mesh_file_reader.cpp hamilton_validator.cpp polygon_validator.cpp)
  target_compile_definitions(test_constraint_files PRIVATE
    PCL_GAMMA_PROGRAM="$<TARGET_FILE:pcl_gamma_reconstruct>")
  add_dependencies(test_constraint_files pcl_gamma_reconstruct)
endif()

# The renderer draws the main job's mesh (a PNG comes out).
if(PCL_GAMMA_BUILD_SAMPLES)
  add_test(NAME render_ply
    COMMAND sh -c "$<TARGET_FILE:pcl_gamma_reconstruct> --quiet ${CMAKE_CURRENT_SOURCE_DIR}/data/bunny.pcd render_test.ply && ${PCL_GAMMA_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/samples/render_ply.py render_test.ply render_test.png && head -c 8 render_test.png | od -An -tx1 | grep -q '89 50 4e 47 0d 0a 1a 0a'"
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
endif()
